//! Published numbers the studies compare against, as printed in the seeds (digest:
//! brief seed-findings; tags: [T] table, [X] text/equation, [F] figure only, [C] computed from the
//! seed's own equations). Signs follow docs/physics.md (dive negative).

/// One row of seed 001 Table 4: a wing case's steady-glide inputs, dive and surfacing.
#[derive(Debug, Clone, Copy)]
pub struct Table4Row {
    pub case: u8,
    /// Piston offset d_p1 on the dive, m.
    pub dive_d_p1_m: f64,
    /// Movable-mass offset d_m1 on the dive, m.
    pub dive_d_m1_m: f64,
    pub surf_d_p1_m: f64,
    pub surf_d_m1_m: f64,
}

impl Table4Row {
    /// Shifter travel between the dive and the surfacing trim, m.
    pub fn travel_m(&self) -> f64 {
        self.dive_d_m1_m - self.surf_d_m1_m
    }
}

const fn t4(case: u8, dive_d_p1_m: f64, dive_d_m1_m: f64, surf_d_p1_m: f64, surf_d_m1_m: f64) -> Table4Row {
    Table4Row { case, dive_d_p1_m, dive_d_m1_m, surf_d_p1_m, surf_d_m1_m }
}

/// Seed 001 Table 4 [T]: steady glides at V = 0.4 m/s, ξ = -25° (dive) / +25° (surfacing).
/// Cases 07/08 have no entry.
pub const TABLE4: [Table4Row; 6] = [
    t4(1, 0.01852, 0.04036, -0.01847, -0.03888),
    t4(2, 0.01896, 0.04522, -0.01889, -0.04307),
    t4(3, 0.01874, 0.04858, -0.01872, -0.04626),
    t4(4, 0.01900, 0.05255, -0.01897, -0.04998),
    t4(5, 0.01883, 0.03163, -0.01875, -0.03085),
    t4(6, 0.01878, 0.02498, -0.01864, -0.02476),
];

/// The Table 4 row of a wing case, if the seed gives one.
pub fn table4(case: u8) -> Option<&'static Table4Row> {
    TABLE4.iter().find(|t| t.case == case)
}
/// Seed 001 §4 [C] (digest): the force-balance trim pitch of Table 4, ≈ ±23.2…23.3°.
pub const TABLE4_PITCH_DEG: (f64, f64) = (23.2, 23.3);

/// Seed 001 eq. 35 [X]: the aft wing (case 06) needs ≈ 51 % less shifter travel than case 04
/// (Table 4 travel ratio 0.04974/0.10253 = 0.485 [C]).
pub const SHIFTER_SAVING_06_VS_04: f64 = 0.51;

/// One row of seed 001 Table 5: a wing case's "maximum-speed" dive.
#[derive(Debug, Clone, Copy)]
pub struct Table5Row {
    pub case: u8,
    pub d_p1_m: f64,
    pub d_m1_m: f64,
    pub glide_angle_deg: f64,
    pub speed_m_s: f64,
}

const fn t5(case: u8, d_p1_m: f64, d_m1_m: f64, glide_angle_deg: f64, speed_m_s: f64) -> Table5Row {
    Table5Row { case, d_p1_m, d_m1_m, glide_angle_deg, speed_m_s }
}

/// Seed 001 Table 5 [T]: "maximum-speed" dive inputs.
pub const TABLE5: [Table5Row; 6] = [
    t5(1, 0.087, 0.0605, -35.1, 1.0295),
    t5(2, 0.093, 0.08, -33.78, 1.033),
    t5(3, 0.1, 0.08, -26.5, 0.9535),
    t5(4, 0.1, 0.08, -17.7, 0.7464),
    t5(5, 0.087, 0.024, -36.0, 1.033),
    t5(6, 0.087, -0.004, -35.8, 1.032),
];

/// The Table 5 row of a wing case, if the seed gives one.
pub fn table5(case: u8) -> Option<&'static Table5Row> {
    TABLE5.iter().find(|t| t.case == case)
}

/// Seed 001 §3 [X]: shifter travel ±0.08 m, piston stroke ±0.1 m, 2 kn at ≈ 35°.
pub const KMOU_SHIFTER_TRAVEL_M: f64 = 0.08;
pub const KMOU_PISTON_STROKE_M: f64 = 0.1;
pub const KMOU_MAX_SPEED_M_S: f64 = 1.029;

/// One column entry of seed 000 Table 3: a group's cycle.
#[derive(Debug, Clone, Copy)]
pub struct Table3Row {
    pub group: u8,
    pub time_min: f64,
    pub range_m: f64,
    pub pitch_deg: f64,
    pub f_m_per_j: f64,
}

const fn t3(group: u8, time_min: f64, range_m: f64, pitch_deg: f64, f_m_per_j: f64) -> Table3Row {
    Table3Row { group, time_min, range_m, pitch_deg, f_m_per_j }
}

/// Seed 000 Table 3 [T], simulation column.
pub const TABLE3_SIM: [Table3Row; 2] = [t3(1, 234.0, 5146.0, 17.0, 0.1204), t3(2, 287.0, 5635.0, 15.0, 0.1316)];
/// Seed 000 Table 3 [T], sea-trial column.
pub const TABLE3_TRIAL: [Table3Row; 2] = [t3(1, 238.0, 4930.0, 16.8, 0.1149), t3(2, 291.0, 5420.0, 14.7, 0.126)];

/// Seed 000 §5 [X]: HGSM range gain over CGSM at 0.2 W, %.
pub const HGSM_GAIN_AT_0_2_W_PCT: f64 = 24.13;
/// Seed 000 [X]: crossover power below which HGSM is better: 0.8 W (§5) / 1.2 W (Conclusions).
pub const CROSSOVER_W_SECTION5: f64 = 0.8;
pub const CROSSOVER_W_CONCLUSIONS: f64 = 1.2;
/// Seed 000 Fig 15 [F]/[X]: the CGSM optimum speed falls to 0.25 m/s below 0.4 W.
pub const CGSM_LOW_POWER_SPEED_M_S: f64 = 0.25;
/// Seed 000 Fig 16 axis [F]: F within 0–0.25 m/J.
pub const F_AXIS_MAX_M_PER_J: f64 = 0.25;

/// Seed 004 [X]: maximum horizontal speed at an equilibrium glide angle of 33°; the digest's
/// check [C]: 35–36.5° for any quadratic polar (drag-dominated limit atan √2 = 35.26°).
pub const UTP_PEAK_GLIDE_DEG: f64 = 33.0;
pub const QUADRATIC_POLAR_PEAK_DEG: (f64, f64) = (35.0, 36.5);
/// Seed 004 [X]: horizontal speed changes by up to 17 % (−0.1…+0.1 m/s) / 16 % (high angles).
pub const UTP_CURRENT_CHANGE_PCT: (f64, f64) = (16.0, 17.0);
