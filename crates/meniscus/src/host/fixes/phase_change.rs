//! `fix phase_change`: evaporation by splitting vapour particles (the reference's model) or
//! by liquid particles changing type when they hold the latent heat (`model latent`, or
//! `model enthalpy` with the interface held at saturation meanwhile).

use super::{Args, Made};
use lmp_script::Result;
use sph::fixes::phase_change::{Chance, Model, NoDonor, PhaseChange, Split, Stream, Weights};
use sph::Fix;

/// `fix ID group phase_change Tc Tt Hwv dr m_new cutoff from_type to_type N seed
/// {P | prob P | ENERGY rate} region RID [attempt n] [units box] [model split|latent|enthalpy]
/// [weights kernel|reference] [random counter|park] [split conserving|half]
/// [nodonor skip|error] [capillary d0] [front φ] [reference]`.
pub fn phase_change(a: &mut Args) -> Result<Made> {
    let cmd = a.cmd;
    let err = |i: usize, m: &str| cmd.error_at(i, format!("fix phase_change: {m}"));
    let tc = cmd.f64_arg(3, "Tc")?;
    let tt = cmd.f64_arg(4, "Tt")?;
    let hwv = cmd.f64_arg(5, "Hwv")?;
    let dr = cmd.f64_arg(6, "dr")?;
    let m_new = cmd.f64_arg(7, "m_new")?;
    let cutoff = cmd.f64_arg(8, "cutoff")?;
    let kind = |i: usize, what: &str| -> Result<u32> {
        let t = cmd.i64_arg(i, what)?;
        u32::try_from(t)
            .ok()
            .filter(|&t| t > 0)
            .ok_or_else(|| err(i, &format!("{what} must be a positive type, found {t}")))
    };
    let from_type = kind(9, "from_type")?;
    let to_type = kind(10, "to_type")?;
    let every = cmd.i64_arg(11, "N")?;
    let seed = cmd.i64_arg(12, "seed")?;
    for (i, v, what) in [(3, tc, "Tc"), (4, tt, "Tt")] {
        if !v.is_finite() {
            return Err(err(i, &format!("{what} must be finite")));
        }
    }
    if !(hwv > 0.0 && hwv.is_finite()) {
        return Err(err(5, "Hwv (latent heat per unit mass) must be positive"));
    }
    for (i, v, what) in [(6, dr, "dr"), (7, m_new, "m_new"), (8, cutoff, "cutoff")] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(err(i, &format!("{what} must be positive")));
        }
    }
    if from_type == to_type {
        return Err(err(10, "from_type and to_type must differ"));
    }
    if every < 1 {
        return Err(err(11, "N must be positive"));
    }
    if !(1..=i32::MAX as i64 - 1).contains(&seed) {
        return Err(err(12, "seed must be a positive 32-bit integer"));
    }
    // the chance: a probability (as the reference reads it, or after `prob`), or ENERGY rate
    let mut k = 13;
    let chance = match cmd.arg(k, "probability or ENERGY")?.text.as_str() {
        "ENERGY" => {
            k += 1;
            let rate = cmd.f64_arg(k, "rate")?;
            if !(rate >= 0.0 && rate.is_finite()) {
                return Err(err(k, "the ENERGY rate must be zero or positive"));
            }
            Chance::Energy(rate)
        }
        w => {
            if w == "prob" {
                k += 1;
            }
            let p = cmd.f64_arg(k, "probability")?;
            if !(p >= 0.0 && p.is_finite()) {
                return Err(err(k, "the probability must be zero or positive"));
            }
            Chance::Prob(p)
        }
    };
    k += 1;
    let mut pc = PhaseChange {
        dr,
        m_new,
        cutoff,
        every: every as u64,
        ..PhaseChange::new(tc, tt, hwv, from_type, to_type, chance)
    }
    .seeded(seed);
    let mut region = false;
    while k + 1 < cmd.words.len() {
        let kw = cmd.words[k + 1].text.as_str();
        if kw == "reference" {
            pc = pc.reference();
            k += 1;
            continue;
        }
        let val = cmd.arg(k + 1, kw)?.text.as_str();
        let bad = || err(k + 1, &format!("unknown value '{val}' for {kw}"));
        match kw {
            "region" => {
                // the reference requires the region but selects nothing with it
                a.st.region(cmd, k + 1, val)?;
                region = true;
            }
            "attempt" => {
                let n = cmd.i64_arg(k + 1, "attempt")?;
                pc.attempts = u32::try_from(n)
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or_else(|| err(k + 1, "attempt must be positive"))?;
            }
            "units" => match val {
                "box" => {}
                "lattice" => {
                    return Err(err(
                        k + 1,
                        "units lattice is not implemented (nor in the reference)",
                    ))
                }
                _ => return Err(bad()),
            },
            "model" => {
                pc.model = match val {
                    "split" => Model::Split,
                    "latent" => Model::Latent,
                    "enthalpy" => Model::Enthalpy,
                    _ => return Err(bad()),
                }
            }
            "weights" => {
                pc.weights = match val {
                    "kernel" => Weights::Kernel,
                    "reference" => Weights::Reference,
                    _ => return Err(bad()),
                }
            }
            "random" => {
                pc.stream = match val {
                    "counter" => Stream::Counter,
                    "park" => Stream::Park,
                    _ => return Err(bad()),
                }
            }
            "split" => {
                pc.split = match val {
                    "conserving" => Split::Conserving,
                    "half" => Split::Half,
                    _ => return Err(bad()),
                }
            }
            "nodonor" => {
                pc.nodonor = match val {
                    "skip" => NoDonor::Skip,
                    "error" => NoDonor::Error,
                    _ => return Err(bad()),
                }
            }
            "capillary" | "front" => {
                let v = cmd.f64_arg(k + 1, kw)?;
                if !(v >= 0.0 && v.is_finite()) {
                    return Err(err(k + 1, &format!("{kw} must be zero or positive")));
                }
                if kw == "capillary" {
                    pc.capillary = v;
                } else if v < 1.0 {
                    pc.front = v;
                } else {
                    return Err(err(k + 1, "front (a vapour fraction) must be below 1"));
                }
            }
            _ => return Err(err(k, &format!("unknown keyword '{kw}'"))),
        }
        k += 2;
    }
    if !region {
        return Err(err(
            2,
            "a region is required (region RID), as in the reference",
        ));
    }
    if (pc.capillary > 0.0 || pc.front > 0.0) && pc.model != Model::Enthalpy {
        return Err(err(2, "capillary and front need model enthalpy"));
    }
    if a.st.reference {
        pc = pc.reference();
    }
    Ok(Made::Engine(Fix::PhaseChange(Box::new(pc))))
}
