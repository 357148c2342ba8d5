//! Sizes that follow from the physics: the initial caps of a given angle, and the sound
//! speeds and background pressures that keep a case weakly compressible and stable.

/// The largest background pressure that the time step `dt` keeps stable at spacing `dx` and
/// density `rho`: `p = ρ (0.4 dx/dt)²`. A uniform pressure p acts on the particle arrangement
/// like a sound speed √(p/ρ) on the particle scale (the force on a particle displaced from
/// even spacing grows with p/dx), so explicit integration needs √(p/ρ)·dt/dx below about
/// 2/π ≈ 0.64 (measured: at nx = 60 a level of 2500, √(p/ρ)dt/dx = 0.66, went unstable); 0.4
/// keeps a margin. With the capillary step `dt = ¼√(ρdx³/(6α))` this is `p = 15.4 α/dx`.
pub fn stable_background_pressure(dx: f64, dt: f64, rho: f64) -> f64 {
    rho * (0.4 * dx / dt).powi(2)
}

/// The circular cap of area π r²/2 (the half-disc of radius `r`) meeting a wall at `theta_deg`
/// (through the cap): returns its circle radius R and the height of its centre above the wall,
/// −R cos θ. The cap's area is R²(θ − sin θ cos θ).
pub fn cap_of_half_disc_area(r: f64, theta_deg: f64) -> (f64, f64) {
    assert!(
        theta_deg > 0.0 && theta_deg < 180.0,
        "cap angle {theta_deg}° outside (0°, 180°)"
    );
    let t = theta_deg.to_radians();
    let big_r = r * (0.5 * std::f64::consts::PI / (t - t.sin() * t.cos())).sqrt();
    (big_r, -big_r * t.cos())
}

/// The spherical cap of the volume 2π r³/3 (the hemisphere of radius `r`) meeting a wall at
/// `theta_deg` (through the cap): returns its sphere radius R and the height of its centre
/// above the wall, −R cos θ. The cap's volume is (π R³/3)(2 + cos θ)(1 − cos θ)².
pub fn cap_of_hemisphere_volume(r: f64, theta_deg: f64) -> (f64, f64) {
    assert!(
        theta_deg > 0.0 && theta_deg < 180.0,
        "cap angle {theta_deg}° outside (0°, 180°)"
    );
    let c = theta_deg.to_radians().cos();
    let big_r = r * (2.0 / ((2.0 + c) * (1.0 - c).powi(2))).cbrt();
    (big_r, -big_r * c)
}

/// The cap of the case's initial droplet at `theta_deg` in dimension `dim`: the area of the
/// half-disc (2-D) or the volume of the hemisphere (3-D) of radius `r`.
pub fn cap_of_half_ball(r: f64, theta_deg: f64, dim: usize) -> (f64, f64) {
    if dim == 3 {
        cap_of_hemisphere_volume(r, theta_deg)
    } else {
        cap_of_half_disc_area(r, theta_deg)
    }
}

/// The sound speed that keeps the density of a droplet of radius `radius` within `delta` of ρ
/// under its Laplace pressure σκ, κ = (d − 1)/R: `c = √(σκ/(ρ δ))`. This is the weakly
/// compressible condition of Morris, Fox & Zhu (1997), `c² ≥ (pressure scale)/(ρ δ)`, with the
/// capillary pressure as the scale. The lecture's c = 10 with α = 1 gives δ = 5–7 % for its
/// droplet at 120°–150°, and the wetting error that follows from it (docs/wetting.md §5).
pub fn laplace_sound_speed(alpha: f64, radius: f64, rho: f64, delta: f64, dim: usize) -> f64 {
    (alpha * (dim as f64 - 1.0) / (radius * rho * delta)).sqrt()
}

/// The sound speed below which the interface layers of a stress-based surface tension go
/// under net tension at spacing `dx`. An interface particle carries a surface stress |c| of
/// about 0.5 α/dx (h = 3dx; largest |c| 64 at nx = 121, 128 at nx = 241 in the lecture's case)
/// against the background pressure ρc² of the lecture's EOS (γ = 1, p_b = 0): at nx = 241 with
/// c = 10 that is 128 against 100, and the interface particles clump (docs/wetting.md §5). This
/// returns the c that keeps α/(ρc²dx) at the lecture's own nx = 121, c = 10 value, 1.21 (stress
/// 0.64 of the background pressure), where the lecture's case is known to work:
/// `c = 10 √(α/(ρ · 121 dx))`, so c ∝ dx^(−1/2) (7.07, 10, 14.14 at nx = 60, 121, 241 for
/// α = 1). The program warns at set-up where the ratio passes 1 (sph::compression).
pub fn interface_sound_speed(alpha: f64, dx: f64, rho: f64) -> f64 {
    10.0 * (alpha / (rho * 121.0 * dx)).sqrt()
}
