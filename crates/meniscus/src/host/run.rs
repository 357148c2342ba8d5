//! `run N [upto] [start N] [stop N] [pre yes/no] [post yes/no] [every M "cmd" ...]`: the
//! step loop with thermo, dumps and output fixes, progress, the summary and blow-ups.

use super::ctx::{Ctx, Data};
use super::{dump, fixes, pair, Meniscus, State};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use lmp_script::{Command, Interpreter, Location, Result, ScriptError};
use sph::{FieldId, Simulation, SphError, View};
use std::time::Instant;

/// Engine hooks during a step: script-defined fields are atom-style variables.
struct StepHooks<'a> {
    interp: &'a mut Interpreter,
    st: &'a State,
    type_mass: Vec<Option<f64>>,
    per_type_mass: bool,
    /// The run's set-up step and last step.
    first_step: u64,
    last_step: u64,
    /// Output fixes (print, ave/time, ...) exist: they may read `press` on any step.
    output_fixes: bool,
}

impl sph::Hooks for StepHooks<'_> {
    fn eval(
        &mut self,
        field: FieldId,
        view: &View,
        out: &mut [f64],
    ) -> std::result::Result<(), String> {
        let name = self
            .st
            .fields
            .get(field.0 as usize)
            .ok_or_else(|| format!("unknown field {}", field.0))?
            .clone();
        let data = Data {
            p: view.particles,
            domain: view.domain,
            step: view.step,
            time: view.time,
            dt: view.dt,
            groups: view.groups,
            fixes: &[],
            outputs: &[],
            type_mass: &self.type_mass,
            per_type_mass: self.per_type_mass,
            virial: None,
        };
        let mut ctx = Ctx {
            data: Some(data),
            st: self.st,
        };
        let v = if super::parallel::size() > 1 {
            let mut part = super::parallel::LocalPart(ctx);
            self.interp.atom_variable(&name, &mut part)
        } else {
            self.interp.atom_variable(&name, &mut ctx)
        }
        .map_err(|e| format!("variable '{name}': {}", e.message))?;
        if v.len() != out.len() {
            return Err(format!(
                "variable '{name}' gave {} values for {} particles",
                v.len(),
                out.len()
            ));
        }
        out.copy_from_slice(&v);
        Ok(())
    }

    /// The pair virial where output may read `press`: the thermo steps (with the set-up and
    /// the run's last step), the restart steps (the continuation's first thermo line reads
    /// it) and, when output fixes exist, every step.
    fn virial_due(&mut self, step: u64) -> bool {
        let every = self.st.thermo.every;
        let restart = self.st.restart.every;
        self.output_fixes
            || step == self.first_step
            || step == self.last_step
            || (every > 0 && step.is_multiple_of(every))
            || (restart > 0 && step.is_multiple_of(restart))
    }
}

struct Opts {
    n: u64,
    pre: bool,
    post: bool,
    every: Option<(u64, Vec<(String, Location)>)>,
}

fn parse(cmd: &Command, step: u64) -> Result<Opts> {
    cmd.expect_args(1, usize::MAX)?;
    let n = cmd.i64_arg(0, "number of steps")?;
    if n < 0 {
        return Err(cmd.error_at(0, "run: the number of steps must not be negative"));
    }
    let mut n = n as u64;
    let (mut pre, mut post, mut every) = (true, true, None);
    let mut upto = false;
    let mut k = 2;
    while k < cmd.words.len() {
        let kw = cmd.words[k].text.as_str();
        match kw {
            "upto" => {
                upto = true;
                k += 1;
            }
            "start" | "stop" => {
                cmd.i64_arg(k, kw)?;
                k += 2;
            }
            "pre" => {
                pre = super::util::yes_no(cmd, k)?;
                k += 2;
            }
            "post" => {
                post = super::util::yes_no(cmd, k)?;
                k += 2;
            }
            "every" => {
                let m = cmd.i64_arg(k, "M")?;
                if m < 1 {
                    return Err(cmd.error_at(k, "run every: M must be positive"));
                }
                let cmds: Vec<(String, Location)> = cmd.words[k + 2..]
                    .iter()
                    .filter(|w| w.text != "NONE")
                    .map(|w| (w.text.clone(), w.loc.shifted(w.quoted as usize)))
                    .collect();
                every = Some((m as u64, cmds));
                k = cmd.words.len();
            }
            o => return Err(cmd.error_at(k - 1, format!("run: unknown keyword '{o}'"))),
        }
    }
    if upto {
        if n < step {
            return Err(cmd.error_at(
                0,
                format!("run upto {n}: the current step {step} is already past it"),
            ));
        }
        n -= step;
    }
    Ok(Opts {
        n,
        pre,
        post,
        every,
    })
}

/// Progress on stderr: a bar on a terminal, otherwise a line every 30 s.
struct Progress {
    bar: Option<ProgressBar>,
    lines: bool,
    last_line: Instant,
    start: Instant,
    total: u64,
    natoms: usize,
}

impl Progress {
    fn new(st: &State, total: u64, natoms: usize) -> Self {
        let bar = (st.progress_bar && total > 0).then(|| {
            let b = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
            b.set_style(
                ProgressStyle::with_template(
                    "{bar:30.cyan/blue} {pos}/{len} steps  {msg}  ETA {eta}",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            b
        });
        Progress {
            bar,
            lines: st.progress_lines,
            last_line: Instant::now(),
            start: Instant::now(),
            total,
            natoms,
        }
    }

    fn tick(&mut self, done: u64, step: u64, time: f64) {
        let el = self.start.elapsed().as_secs_f64().max(1e-9);
        let rate = done as f64 * self.natoms as f64 / el;
        if let Some(b) = &self.bar {
            b.set_position(done);
            if done.is_multiple_of(10) || done == self.total {
                b.set_message(format!(
                    "step {step}  t = {}  {:.3e} particle-steps/s",
                    meniscus_io::fmt_g(time),
                    rate
                ));
            }
        } else if self.lines && self.last_line.elapsed().as_secs() >= 30 {
            self.last_line = Instant::now();
            let eta = if done > 0 {
                el / done as f64 * (self.total - done) as f64
            } else {
                0.0
            };
            eprintln!(
                "[meniscus] step {step} ({done}/{} of this run), t = {}, {:.3e} particle-steps/s, ETA {:.0} s",
                self.total,
                meniscus_io::fmt_g(time),
                rate,
                eta
            );
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// Thermo line bookkeeping within one run.
fn thermo_line(st: &State, sim: &Simulation, interp: &mut Interpreter, header: bool) -> Result<()> {
    let mut ctx = Ctx {
        data: Some(Data::from_sim(sim)),
        st,
    };
    if header {
        let h = st.thermo.header();
        interp.output().message(&h);
    }
    let line = st.thermo.line(&mut ctx, interp).map_err(|e| ScriptError {
        message: format!("thermo output: {}", e.message),
        loc: e.loc,
    })?;
    interp.output().message(&line);
    Ok(())
}

/// Output at the set-up of a run (step 0 of it) or after a step.
fn output(
    st: &State,
    sim: &Simulation,
    dumps: &mut [dump::Dump],
    hfixes: &mut [fixes::HostFix],
    interp: &mut Interpreter,
    setup: bool,
) -> Result<()> {
    let data = Data::from_sim(sim);
    if !setup {
        fixes::end_of_step(hfixes, st, data, interp)?;
    }
    for d in dumps.iter_mut() {
        if dump::due(d, sim.step, setup) {
            let mut ctx = Ctx {
                data: Some(data),
                st,
            };
            dump::write(d, &mut ctx, interp)?;
        }
    }
    if !setup {
        super::restart::after_step(st, sim, hfixes)?;
    }
    Ok(())
}

/// `run`.
pub fn execute(m: &mut Meniscus, interp: &mut Interpreter, cmd: &Command) -> Result<()> {
    let step0 = super::need_sim(&mut m.sim, cmd)?.step;
    let o = parse(cmd, step0)?;
    pair::check(m).map_err(|e| ScriptError::at(cmd.loc(), format!("run: {e}")))?;
    if let Some(sim) = &m.sim {
        super::guard::check_run(cmd, sim, m.st.skin)?;
    }
    super::restart::before_run(m);
    let chunk = o.every.as_ref().map_or(o.n.max(1), |(mm, _)| *mm);
    let mut left = o.n;
    let mut first = true;
    loop {
        let this = if o.every.is_some() {
            chunk.min(left)
        } else {
            left
        };
        m.st.fresh = false;
        run_chunk(m, interp, cmd, this, first || o.pre, o.post)?;
        m.st.fresh = true;
        left -= this;
        first = false;
        if let Some((_, cmds)) = &o.every {
            for (text, loc) in cmds {
                interp.execute_str(text, loc, m)?;
                if interp.quit_requested().is_some() {
                    return Ok(());
                }
            }
            if m.sim.is_none() && left > 0 {
                return Err(ScriptError::at(
                    cmd.loc(),
                    "run every: the commands between the chunks deleted the simulation box (clear)",
                ));
            }
        }
        if left == 0 || o.every.is_none() {
            break;
        }
    }
    Ok(())
}

fn run_chunk(
    m: &mut Meniscus,
    interp: &mut Interpreter,
    cmd: &Command,
    n: u64,
    pre: bool,
    post: bool,
) -> Result<()> {
    let Meniscus { sim, st } = m;
    let sim = super::need_sim(sim, cmd)?;
    let mut dumps = std::mem::take(&mut st.dumps);
    let mut hfixes = std::mem::take(&mut st.hfixes);
    st.run_start_step = sim.step;
    st.run_start = Instant::now();
    sim.neighbor.skin = st.skin;
    sim.neighbor.schedule = st.reference.then_some(st.neigh);
    sim.reference_ghosts = st.reference;
    let mut r = super::parallel::distribute(sim, st, cmd);
    if r.is_ok() {
        r = chunk_loop(sim, st, interp, cmd, n, pre, post, &mut dumps, &mut hfixes);
    }
    if r.is_ok() {
        // the whole system on every process again, for the commands after the run
        super::parallel::collect(sim);
    }
    // fixes and dumps defined meanwhile (none can be) stay; ours go back
    dumps.append(&mut st.dumps);
    hfixes.append(&mut st.hfixes);
    st.dumps = dumps;
    st.hfixes = hfixes;
    r
}

#[allow(clippy::too_many_arguments)]
fn chunk_loop(
    sim: &mut Simulation,
    st: &State,
    interp: &mut Interpreter,
    cmd: &Command,
    n: u64,
    pre: bool,
    post: bool,
    dumps: &mut [dump::Dump],
    hfixes: &mut [fixes::HostFix],
) -> Result<()> {
    let natoms = sim.particles.n_local();
    let first_step = sim.step;
    let t_setup = Instant::now();
    {
        let mut hooks = StepHooks {
            interp,
            st,
            type_mass: sim.type_mass.clone(),
            per_type_mass: sim.per_type_mass,
            first_step,
            last_step: first_step + n,
            output_fixes: !hfixes.is_empty(),
        };
        if pre || sim.neighbor_list().offsets.is_empty() {
            sim.setup(&mut hooks)
                .map_err(|e| fail(sim, st, &mut *hooks.interp, cmd, e))?;
        }
    }
    let _ = t_setup;
    if pre {
        interp.output().message(&format!(
            "Setting up run of {n} steps with {natoms} atoms (meniscus, {} threads)",
            rayon::current_num_threads()
        ));
        super::run_warnings::tension_warnings(sim, interp);
    }
    super::parallel::on_whole(sim, true, |sim| {
        thermo_line(st, sim, interp, true)?;
        output(st, sim, dumps, hfixes, interp, true)
    })?;
    let rebuilds0 = sim.rebuilds;
    let traffic0 = sim.halo_traffic();
    let timings0 = sim.timings;
    let mut progress = Progress::new(st, n, natoms);
    let start = Instant::now();
    let every = st.thermo.every;
    let mut last_thermo = sim.step;
    let mut out_time = 0.0;
    // the pool's other workers poll for work between the step's parallel loops
    let warm = crate::warm::WarmPool::new();
    for k in 0..n {
        warm.arm();
        {
            let mut hooks = StepHooks {
                interp,
                st,
                type_mass: sim.type_mass.clone(),
                per_type_mass: sim.per_type_mass,
                first_step,
                last_step: first_step + n,
                output_fixes: !hfixes.is_empty(),
            };
            if let Err(e) = sim.step(&mut hooks) {
                progress.finish();
                return Err(fail(sim, st, hooks.interp, cmd, e));
            }
        }
        let t_out = Instant::now();
        let thermo_due = (every > 0 && sim.step.is_multiple_of(every)) || k + 1 == n;
        // the output fixes may act on any step
        let gather =
            thermo_due || !hfixes.is_empty() || dumps.iter().any(|d| dump::due(d, sim.step, false));
        super::parallel::on_whole(sim, gather, |sim| {
            output(st, sim, dumps, hfixes, interp, false)?;
            match &progress.bar {
                _ if !thermo_due => Ok(()),
                Some(b) => b.suspend(|| thermo_line(st, sim, interp, false)),
                None => thermo_line(st, sim, interp, false),
            }
        })?;
        if thermo_due {
            last_thermo = sim.step;
        }
        out_time += t_out.elapsed().as_secs_f64();
        progress.tick(k + 1, sim.step, sim.time);
    }
    let _ = last_thermo;
    progress.finish();
    let loop_time = start.elapsed().as_secs_f64();
    let natoms = super::parallel::count(sim);
    interp.output().message(&format!(
        "Loop time of {} on {} procs ({} threads) for {n} steps with {natoms} atoms ({} passes)",
        meniscus_io::fmt_g(loop_time),
        super::parallel::size(),
        rayon::current_num_threads(),
        sim.path()
    ));
    let decomposition = super::parallel::summary(sim, n, traffic0);
    if post {
        for l in &decomposition {
            interp.output().message(l);
        }
        let rate = if loop_time > 0.0 {
            (n as f64 * natoms as f64) / loop_time
        } else {
            0.0
        };
        let t = sim.timings;
        let rows = [
            ("Neigh", t.neighbor - timings0.neighbor),
            ("Halo", t.halo - timings0.halo),
            ("Density", t.density - timings0.density),
            ("Colour", t.colour - timings0.colour),
            ("Prepare", t.prepare - timings0.prepare),
            ("Force", t.force - timings0.force),
            ("Integrate", t.integrate - timings0.integrate),
            ("Output", out_time + t.output - timings0.output),
        ];
        let out = interp.output();
        out.message("");
        out.message(&format!("Performance: {rate:.4e} particle-steps/s"));
        out.message(&format!(
            "Neighbours per particle: {:.2} (mean)   neighbour-list rebuilds: {}",
            sim.neighbor_list().mean_neighbors(),
            sim.rebuilds - rebuilds0
        ));
        if let Some(peak) = peak_resident_bytes() {
            // the whole process: the cost of a particle, for the linear growth with N
            out.message(&format!(
                "Memory: {:.0} bytes per particle ({:.1} MB peak resident)",
                peak as f64 / natoms.max(1) as f64,
                peak as f64 / 1e6
            ));
        }
        out.message("");
        out.message("Section  |  time (s)  | %total");
        out.message("---------+------------+-------");
        let other = loop_time - rows.iter().map(|r| r.1).sum::<f64>();
        for (name, s) in rows.iter().copied().chain([("Other", other.max(0.0))]) {
            let pct = if loop_time > 0.0 {
                100.0 * s / loop_time
            } else {
                0.0
            };
            out.message(&format!("{name:<9}| {s:>10.4} | {pct:5.1}"));
        }
        out.message("");
        super::run_warnings::compression_warnings(sim, interp);
    }
    Ok(())
}

/// The process's peak resident memory (`VmHWM` in /proc/self/status), where the system
/// reports it.
fn peak_resident_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// A failed set-up or step: on a blow-up the last good state goes next to the log.
fn fail(
    sim: &Simulation,
    st: &State,
    interp: &mut Interpreter,
    cmd: &Command,
    e: SphError,
) -> ScriptError {
    let mut msg = format!("run: {e}");
    if sim.distributed() && matches!(e, SphError::BlowUp { .. }) {
        msg.push_str("\nthe last good state is not written over several processes");
    } else if matches!(e, SphError::BlowUp { .. }) {
        let dir = interp
            .output()
            .log_path()
            .and_then(|p| p.parent().map(|d| d.to_path_buf()))
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or_else(|| st.fallback_dir.clone());
        let path = dir.join("meniscus.last_good.data");
        match sim.last_good() {
            Some(snap) => {
                let style = if sim.per_type_mass {
                    super::AtomStyle::Meso
                } else {
                    super::AtomStyle::Multiphase
                };
                let text = super::data::format_data(
                    &snap.particles,
                    &snap.domain,
                    sim.ntypes,
                    style,
                    &sim.type_mass,
                    snap.step,
                );
                match std::fs::write(&path, text) {
                    Ok(()) => msg.push_str(&format!(
                        "\nthe last good state (step {}) was written to {} (read it back with read_data)",
                        snap.step,
                        path.display()
                    )),
                    Err(err) => msg.push_str(&format!("\ncould not write the last good state to {}: {err}", path.display())),
                }
            }
            None => msg.push_str("\nno good state was kept to write"),
        }
    }
    ScriptError::at(cmd.loc(), msg)
}
