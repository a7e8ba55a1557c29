//! Buoyancy engines (docs/physics.md §7): the oil bladder (Petrel-L, seed 000, volume-varied),
//! the piston ballast tank (seed 001 eqs 26–28, weight-varied) and the water-ballast pump
//! (seed 002, weight-varied; also the Leonard–Graver reference's ballast).
//!
//! Each engine has one scalar state, in its own unit:
//! - oil bladder: external bladder volume `V_ext`, m³ (absolute);
//! - piston: piston displacement `d_p1`, m (0 = neutral, positive draws water in = heavier);
//! - water pump: ballast water mass `m_b`, kg (absolute).
//!
//! The state moves toward its (clamped) target at most at the engine's rate through the smooth
//! law `rate_max σ(err / (rate_max tau))` with the algebraic sigmoid `σ(x) = x / sqrt(1 + x²)`
//! (like `tanh`: slope 1 at 0, limits ±1; a quarter of its cost), so the ODE stays smooth. Weight-varied engines
//! change `m_b`; like Leonard–Graver we neglect the momentum flux of the water taken in.
//!
//! Energy: no engine books less electrical energy than the hydraulic work `∫ p dV` it does
//! against the sea's gauge pressure `p` (docs/physics §7). The oil pump books seed 000's power
//! fit, floored at `p Q`; the piston books its motor plus `p Q / η` while expelling water; the
//! water pump books its fixed `P_0` plus `p Q / η` while draining. Flow driven in by the sea
//! (the valve venting oil back, a piston or pump taking water in) does no work against it and
//! books only the fixed draw.

/// Seed 000 eq. 28 pump flow fit, `P = rho0 g z / 1e6` gauge in MPa: `Q = 0.0158 P^3 - 0.2536 P^2 - 0.3487 P + 101.9852`
/// mL/min (1.70 mL/s at 0 MPa, 1.48 mL/s at 10 MPa). Returned in m³/s.
pub fn petrel_pump_flow_m3_s(p_mpa: f64) -> f64 {
    let p = p_mpa.max(0.0);
    let ml_min = ((0.0158 * p - 0.2536) * p - 0.3487) * p + 101.9852;
    ml_min * 1e-6 / 60.0
}

/// Seed 000 eq. 29 pump electrical power fit `P_pump = 1.9168 P + 22.7191` W, `P` gauge in MPa
/// (22.7 W at the surface, 41.9 W at 10 MPa).
pub fn petrel_pump_power_w(p_mpa: f64) -> f64 {
    1.9168 * p_mpa.max(0.0) + 22.7191
}

/// Electrical power of the Petrel-L oil pump at full flow `q_m3_s`: the seed-000 fit (at the fit
/// pressure `p_mpa`), but never less than the hydraulic power `p Q` against the sea's gauge
/// pressure `p_gauge_pa`. The fits extrapolate below it beyond about 24 MPa (2.4 km, where the
/// cubic flow fit grows fast), far outside the 1000 m (10 MPa) vehicle they were fitted for.
pub fn oil_pump_power_w(p_mpa: f64, q_m3_s: f64, p_gauge_pa: f64) -> f64 {
    petrel_pump_power_w(p_mpa).max(p_gauge_pa * q_m3_s)
}

/// Algebraic sigmoid `σ(x) = x / sqrt(1 + x²)`: odd, `σ'(0) = 1`, `σ(±∞) = ±1`,
/// `σ'(x) = (1 - σ²)^{3/2}`.
#[inline]
pub fn sigmoid(x: f64) -> f64 {
    x / (1.0 + x * x).sqrt()
}

/// Smooth rate limiter `rate_max σ(err / (rate_max tau))` (units of the state per second):
/// `≈ err / tau` near the target, at most `rate_max`.
#[inline]
pub fn smooth_rate(err: f64, rate_max: f64, tau_s: f64) -> f64 {
    if rate_max <= 0.0 {
        return 0.0;
    }
    rate_max * sigmoid(err / (rate_max * tau_s))
}

/// An offset point mass in body axes (kg, m).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointMass {
    pub mass_kg: f64,
    pub r1_m: f64,
    pub r3_m: f64,
}

/// What the engine adds to the vehicle at a given engine state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EngineLoad {
    /// External (displacing) volume, m³ (oil bladder only).
    pub v_ext_m3: f64,
    /// Ballast water (weight-varied engines).
    pub ballast: PointMass,
    /// Piston mass (piston engine only).
    pub piston: PointMass,
}

/// Rate of the engine state and the electrical power it draws.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EngineRate {
    /// d(state)/dt in the engine's unit per second.
    pub rate: f64,
    /// Pump (or piston motor) electrical power, W.
    pub pump_power_w: f64,
    /// Valve electrical power, W.
    pub valve_power_w: f64,
}

/// Oil-bladder engine (seed 000).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OilBladder {
    /// Smallest and largest bladder volume, m³.
    pub min_m3: f64,
    pub max_m3: f64,
    /// Solenoid-valve flow when venting (seed 000: 24 mL/s), m³/s; the valve energy is
    /// `P_valve |ΔV| / Q_valve` (seed 000 eq. 27 with the oil amount as a volume).
    pub valve_flow_m3_s: f64,
    /// Valve power while open (seed 000: 5 W).
    pub valve_power_w: f64,
    /// Smoothing time constant of the rate law, s.
    pub tau_s: f64,
    /// Density used in the seed-000 gauge pressure `P = rho0 g z` of the pump fits, kg/m³.
    pub fit_rho_kg_m3: f64,
}

/// Piston ballast tank (seed 001 eqs 26–28): `m_b = m_bi + (rho π r²) d_p1` at `r_bi1 + d_p1/2`,
/// piston mass `m_p` at `r_pi1 + d_p1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piston {
    /// `rho π r²`, kg of water per metre of stroke (seed 001: 17.67 kg/m).
    pub mass_per_stroke_kg_m: f64,
    /// Stroke limit `|d_p1| ≤ stroke_m` (seed 001: 0.1 m).
    pub stroke_m: f64,
    /// Water in the tank at `d_p1 = 0`, kg (set so that `d_p1 = 0` is neutral).
    pub m_bi_kg: f64,
    /// Tank water centre at `d_p1 = 0`, body x1 and x3, m.
    pub r_bi1_m: f64,
    pub r_b3_m: f64,
    /// Piston mass and its position at `d_p1 = 0`, kg and m.
    pub m_p_kg: f64,
    pub r_pi1_m: f64,
    pub r_pi3_m: f64,
    /// Piston speed limit, m/s.
    pub speed_m_s: f64,
    /// Motor power at full speed (friction/electronics), W.
    pub motor_power_w: f64,
    /// Efficiency of pushing water out against the sea pressure.
    pub efficiency: f64,
    pub tau_s: f64,
    /// Water density of the tank contents (the reference density), kg/m³.
    pub rho_ref_kg_m3: f64,
}

/// Water-ballast pump (seed 002): a unidirectional pump with a three-position valve takes in or
/// drains water, `m_b' = ± rho Q`. Draining pushes the water out against the sea pressure and
/// draws `P = P_0 + p Q / η` (gauge `p`); taking water in, the sea pressure drives the flow
/// through the valve and the pump draws only its fixed `P_0` (both scaled by the share of full
/// flow the smooth rate law runs at).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaterPump {
    pub min_kg: f64,
    pub max_kg: f64,
    /// Pump volume flow, m³/s.
    pub flow_m3_s: f64,
    /// Fixed pump power `P_0` while running at full flow (motor and electronics, no head), W.
    pub power_w: f64,
    /// Efficiency `η` in (0, 1] of the work against the sea pressure.
    pub efficiency: f64,
    /// Ballast water centre, body frame, m.
    pub r_b1_m: f64,
    pub r_b3_m: f64,
    pub tau_s: f64,
    pub rho_ref_kg_m3: f64,
}

/// A resolved buoyancy engine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Engine {
    OilBladder(OilBladder),
    Piston(Piston),
    WaterPump(WaterPump),
}

impl Engine {
    /// Allowed range of the engine state.
    pub fn limits(&self) -> (f64, f64) {
        match self {
            Engine::OilBladder(o) => (o.min_m3, o.max_m3),
            Engine::Piston(p) => (-p.stroke_m, p.stroke_m),
            Engine::WaterPump(w) => (w.min_kg, w.max_kg),
        }
    }

    /// Smoothing time constant of the rate law, s.
    pub fn tau_s(&self) -> f64 {
        match self {
            Engine::OilBladder(o) => o.tau_s,
            Engine::Piston(p) => p.tau_s,
            Engine::WaterPump(w) => w.tau_s,
        }
    }

    /// Masses and volume the engine contributes at state `s`.
    #[inline]
    pub fn load(&self, s: f64) -> EngineLoad {
        match self {
            Engine::OilBladder(_) => EngineLoad { v_ext_m3: s, ..Default::default() },
            Engine::Piston(p) => EngineLoad {
                v_ext_m3: 0.0,
                ballast: PointMass {
                    mass_kg: p.m_bi_kg + p.mass_per_stroke_kg_m * s,
                    r1_m: p.r_bi1_m + 0.5 * s,
                    r3_m: p.r_b3_m,
                },
                piston: PointMass { mass_kg: p.m_p_kg, r1_m: p.r_pi1_m + s, r3_m: p.r_pi3_m },
            },
            Engine::WaterPump(w) => EngineLoad {
                v_ext_m3: 0.0,
                ballast: PointMass { mass_kg: s, r1_m: w.r_b1_m, r3_m: w.r_b3_m },
                piston: PointMass::default(),
            },
        }
    }

    /// Rate toward `target` (clamped into the limits) at gauge pressure `p_gauge_pa`, and power.
    #[inline]
    pub fn rate(&self, s: f64, target: f64, p_gauge_pa: f64, g_m_s2: f64, z_m: f64) -> EngineRate {
        let (lo, hi) = self.limits();
        let err = target.clamp(lo, hi) - s;
        match self {
            Engine::OilBladder(o) => {
                if err >= 0.0 {
                    // pumping oil out into the bladder (seed 000 pump fits, P = rho0 g z)
                    let p_mpa = o.fit_rho_kg_m3 * g_m_s2 * z_m.max(0.0) / 1e6;
                    let q = petrel_pump_flow_m3_s(p_mpa);
                    let rate = smooth_rate(err, q, o.tau_s);
                    EngineRate {
                        rate,
                        pump_power_w: oil_pump_power_w(p_mpa, q, p_gauge_pa) * rate / q,
                        valve_power_w: 0.0,
                    }
                } else {
                    let q = o.valve_flow_m3_s;
                    let rate = smooth_rate(err, q, o.tau_s);
                    EngineRate { rate, pump_power_w: 0.0, valve_power_w: o.valve_power_w * rate.abs() / q }
                }
            }
            Engine::Piston(p) => {
                let rate = smooth_rate(err, p.speed_m_s, p.tau_s);
                let area_m2 = p.mass_per_stroke_kg_m / p.rho_ref_kg_m3;
                // expelling water (rate < 0) works against the sea pressure
                let hydraulic_w = (-rate).max(0.0) * area_m2 * p_gauge_pa.max(0.0) / p.efficiency;
                EngineRate {
                    rate,
                    pump_power_w: p.motor_power_w * rate.abs() / p.speed_m_s + hydraulic_w,
                    valve_power_w: 0.0,
                }
            }
            Engine::WaterPump(w) => {
                let mdot = w.rho_ref_kg_m3 * w.flow_m3_s;
                let rate = smooth_rate(err, mdot, w.tau_s);
                // draining (rate < 0) pushes the water out against the sea pressure
                let drained_m3_s = (-rate).max(0.0) / w.rho_ref_kg_m3;
                EngineRate {
                    rate,
                    pump_power_w: w.power_w * rate.abs() / mdot + p_gauge_pa.max(0.0) * drained_m3_s / w.efficiency,
                    valve_power_w: 0.0,
                }
            }
        }
    }

    /// Net-buoyancy mass change per unit of engine state near state `s`, kg per unit
    /// (`d m0 / d s`): `-rho` for the bladder, `+rho π r²` for the piston, `+1` for the pump.
    pub fn dm0_ds(&self, rho_kg_m3: f64) -> f64 {
        match self {
            Engine::OilBladder(_) => -rho_kg_m3,
            Engine::Piston(p) => p.mass_per_stroke_kg_m,
            Engine::WaterPump(_) => 1.0,
        }
    }

    /// Time the engine needs to move from state `from` to `to` at its slowest nominal rate
    /// (the Petrel-L pump at 10 MPa), plus five smoothing time constants, s.
    pub fn travel_time_s(&self, from: f64, to: f64) -> f64 {
        let d = (to - from).abs();
        let (rate, tau) = match self {
            Engine::OilBladder(o) if to > from => (petrel_pump_flow_m3_s(10.0), o.tau_s),
            Engine::OilBladder(o) => (o.valve_flow_m3_s, o.tau_s),
            Engine::Piston(p) => (p.speed_m_s, p.tau_s),
            Engine::WaterPump(w) => (w.rho_ref_kg_m3 * w.flow_m3_s, w.tau_s),
        };
        d / rate + 5.0 * tau
    }

    /// Engine state change (from neutral) that makes the vehicle `dm0_kg` heavier in water,
    /// so autopilot amounts can be given as "heavier by" (dive) or "lighter by" (climb).
    pub fn heavier_sign(&self) -> f64 {
        match self {
            Engine::OilBladder(_) => -1.0,
            _ => 1.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn pump_fits_match_seed_000() {
        assert!((petrel_pump_power_w(0.0) - 22.7).abs() < 0.05);
        assert!((petrel_pump_power_w(10.0) - 41.9).abs() < 0.05);
        assert!((petrel_pump_flow_m3_s(0.0) * 1e6 - 1.70).abs() < 0.01);
        assert!((petrel_pump_flow_m3_s(10.0) * 1e6 - 1.48).abs() < 0.01);
    }

    /// The fits' coefficients as seed 000 prints them (eqs. 28–29), evaluated by hand at 0, 5 and
    /// 10 MPa: every printed digit matters (a slope of 1.9186 instead of 1.9168 is 0.018 W off at
    /// 10 MPa, inside the rounded check above).
    #[test]
    fn pump_fits_carry_every_printed_digit() {
        // P_pump = 1.9168 P + 22.7191
        for (p, want_w) in [(0.0, 22.7191), (5.0, 32.3031), (10.0, 41.8871)] {
            assert!((petrel_pump_power_w(p) - want_w).abs() < 1e-9, "{p} MPa: {}", petrel_pump_power_w(p));
        }
        // Q = 0.0158 P³ − 0.2536 P² − 0.3487 P + 101.9852 mL/min
        for (p, want_ml_min) in [(0.0, 101.9852), (5.0, 95.8767), (10.0, 88.9382)] {
            let got = petrel_pump_flow_m3_s(p) * 60.0 * 1e6;
            assert!((got - want_ml_min).abs() < 1e-9, "{p} MPa: {got} mL/min");
        }
    }

    /// Seed 001 eqs 26–29: the tank water `m_bi + ρπr² d_p1` sits at `r_bi + d_p1/2` (eq. 27
    /// expands that product), the piston at `r_pi + d_p1`, and `m0` changes by `ρπr² d_p1`.
    /// A seed-001 piston tank (17.67 kg/m, ±0.1 m) with designer constants around it.
    fn seed001_piston() -> Piston {
        Piston {
            mass_per_stroke_kg_m: 17.67,
            stroke_m: 0.1,
            m_bi_kg: 2.0,
            r_bi1_m: -0.3,
            r_b3_m: 0.01,
            m_p_kg: 1.0,
            r_pi1_m: -0.25,
            r_pi3_m: 0.0,
            speed_m_s: 0.002,
            motor_power_w: 5.0,
            efficiency: 0.5,
            tau_s: 2.0,
            rho_ref_kg_m3: 1025.0,
        }
    }

    #[test]
    fn piston_geometry_follows_seed_001() {
        let p = seed001_piston();
        let e = Engine::Piston(p);
        for d in [-0.1, -0.03, 0.0, 0.05, 0.1] {
            let l = e.load(d);
            let k = p.mass_per_stroke_kg_m;
            // eq. 27 numerator of the ballast term
            let eq27 = p.m_bi_kg * p.r_bi1_m + k * d * p.r_bi1_m + 0.5 * d * p.m_bi_kg + 0.5 * d * d * k;
            assert!((l.ballast.mass_kg * l.ballast.r1_m - eq27).abs() < 1e-12, "d {d}");
            assert!((l.ballast.mass_kg - (p.m_bi_kg + k * d)).abs() < 1e-12);
            assert!((l.piston.r1_m - (p.r_pi1_m + d)).abs() < 1e-15 && l.piston.mass_kg == p.m_p_kg);
            assert_eq!(l.v_ext_m3, 0.0);
        }
        assert_eq!(e.dm0_ds(1025.0), 17.67);
    }

    /// The piston (seed 001) expelling water at depth pays the hydraulic work: its power is the
    /// motor's share plus `p A |d_p1'| / η` with the bore `A = (rho π r²) / rho`; drawing water in,
    /// the sea pressure pushes the piston and only the motor's share is paid.
    #[test]
    fn piston_pays_the_sea_pressure_only_when_expelling() {
        let p = seed001_piston();
        let e = Engine::Piston(p);
        let p_pa = 1e6;
        let bore_m2 = 17.67 / 1025.0; // 0.01724 m², r ≈ 74 mm
        let out = e.rate(0.05, -0.1, p_pa, 9.81, 100.0);
        assert!(out.rate < 0.0 && (out.rate / -0.002 - 1.0).abs() < 1e-3, "{}", out.rate);
        let speed = out.rate.abs();
        let want = 5.0 * speed / 0.002 + p_pa * bore_m2 * speed / 0.5; // ≈ 5 W + 69 W
        assert!((out.pump_power_w - want).abs() < 1e-9 * want && out.pump_power_w > 73.0, "{}", out.pump_power_w);
        let inward = e.rate(-0.05, 0.1, p_pa, 9.81, 100.0);
        assert!(inward.rate > 0.0 && (inward.pump_power_w - 5.0 * inward.rate / 0.002).abs() < 1e-12);
    }

    /// The water pump draws `P_0 + p Q / η` draining against the sea pressure and only `P_0`
    /// taking water in (both at full flow); scaled by the share of full flow it runs at.
    #[test]
    fn water_pump_pays_the_sea_pressure_only_when_draining() {
        let w = WaterPump {
            min_kg: 0.0,
            max_kg: 2.0,
            flow_m3_s: 20e-6,
            power_w: 10.0,
            efficiency: 0.5,
            r_b1_m: 0.0,
            r_b3_m: 0.0,
            tau_s: 1.0,
            rho_ref_kg_m3: 1025.0,
        };
        let e = Engine::WaterPump(w);
        let p_pa = 1e6; // ≈ 100 m
        let drain = e.rate(1.5, 0.0, p_pa, 9.81, 100.0);
        let full = 1025.0 * 20e-6;
        assert!((drain.rate / -full - 1.0).abs() < 1e-3);
        let want = (10.0 + p_pa * 20e-6 / 0.5) * drain.rate.abs() / full; // 10 W + 40 W
        assert!((drain.pump_power_w - want).abs() < 1e-9 * want && drain.pump_power_w > 49.9);
        let intake = e.rate(0.5, 2.0, p_pa, 9.81, 100.0);
        assert!((intake.pump_power_w - 10.0 * intake.rate / full).abs() < 1e-12 && intake.rate > 0.0);
        // at the surface draining costs only the fixed draw
        let surface = e.rate(1.5, 0.0, 0.0, 9.81, 0.0);
        assert!((surface.pump_power_w - 10.0 * surface.rate.abs() / full).abs() < 1e-12);
    }

    /// Beyond about 2.4 km the seed-000 fits would book less than the hydraulic power `p Q`; the
    /// oil pump is then booked at `p Q`. At 1000 m the fit stands (41.9 W against ≈15 W of `p Q`).
    #[test]
    fn oil_pump_never_books_less_than_the_hydraulic_power() {
        for (p_mpa, fit_wins) in [(0.0, true), (10.0, true), (20.0, true), (30.0, false), (50.0, false)] {
            let p_pa = p_mpa * 1e6;
            let q = petrel_pump_flow_m3_s(p_mpa);
            let w = oil_pump_power_w(p_mpa, q, p_pa);
            assert!(w >= p_pa * q && w >= petrel_pump_power_w(p_mpa), "{p_mpa} MPa");
            assert_eq!(w == petrel_pump_power_w(p_mpa), fit_wins, "{p_mpa} MPa: {w} W vs p Q = {} W", p_pa * q);
        }
    }

    /// Oil bladder (seed 000): venting at 24 mL/s draws 5 W, so `W_valve = P_valve |ΔV| / Q_valve`;
    /// pumping runs at the mL/min fit and draws the pump-power fit at `P = rho0 g z`.
    #[test]
    fn oil_bladder_rates_and_powers() {
        let o = OilBladder {
            min_m3: 0.0,
            max_m3: 3e-3,
            valve_flow_m3_s: 24e-6,
            valve_power_w: 5.0,
            tau_s: 2.0,
            fit_rho_kg_m3: 1021.8,
        };
        let e = Engine::OilBladder(o);
        let vent = e.rate(2e-3, 0.0, 0.0, 9.8, 0.0);
        // 2 L from target the smooth law runs within 0.1 % of full speed
        assert!((vent.rate / -24e-6 - 1.0).abs() < 1e-3 && (vent.valve_power_w / 5.0 - 1.0).abs() < 1e-3);
        assert!((vent.valve_power_w / vent.rate.abs() - 5.0 / 24e-6).abs() < 1e-6 * 5.0 / 24e-6);
        assert_eq!(vent.pump_power_w, 0.0);
        // at 998.0 m, rho0 g z = 10 MPa: 88.9 mL/min and 41.9 W
        let z = 10e6 / (1021.8 * 9.8);
        let pump = e.rate(0.0, 2e-3, 0.0, 9.8, z);
        assert!((pump.rate * 60e6 / 88.938 - 1.0).abs() < 1e-3, "{} mL/min", pump.rate * 60e6);
        assert!((pump.pump_power_w / 41.887 - 1.0).abs() < 1e-3 && pump.valve_power_w == 0.0);
    }
}
