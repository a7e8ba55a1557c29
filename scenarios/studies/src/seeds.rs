//! Published numbers the studies compare against, as printed in the seeds (digest:
//! brief seed-findings; tags: [T] table, [X] text/equation, [F] figure only, [C] computed from the
//! seed's own equations). Signs follow docs/physics.md (dive negative).

/// Seed 001 Table 4 [T]: steady glides at V = 0.4 m/s, ξ = -25° (dive) / +25° (surfacing):
/// (case, dive d_p1, dive d_m1, surf d_p1, surf d_m1), m. Cases 07/08 have no entry.
pub const TABLE4: [(u8, f64, f64, f64, f64); 6] = [
    (1, 0.01852, 0.04036, -0.01847, -0.03888),
    (2, 0.01896, 0.04522, -0.01889, -0.04307),
    (3, 0.01874, 0.04858, -0.01872, -0.04626),
    (4, 0.01900, 0.05255, -0.01897, -0.04998),
    (5, 0.01883, 0.03163, -0.01875, -0.03085),
    (6, 0.01878, 0.02498, -0.01864, -0.02476),
];
/// Seed 001 §4 [C] (digest): the force-balance trim pitch of Table 4, ≈ ±23.2…23.3°.
pub const TABLE4_PITCH_DEG: (f64, f64) = (23.2, 23.3);

/// Seed 001 eq. 35 [X]: the aft wing (case 06) needs ≈ 51 % less shifter travel than case 04
/// (Table 4 travel ratio 0.04974/0.10253 = 0.485 [C]).
pub const SHIFTER_SAVING_06_VS_04: f64 = 0.51;

/// Seed 001 Table 5 [T]: "maximum-speed" dive inputs (case, d_p1, d_m1, glide angle °, V m/s).
pub const TABLE5: [(u8, f64, f64, f64, f64); 6] = [
    (1, 0.087, 0.0605, -35.1, 1.0295),
    (2, 0.093, 0.08, -33.78, 1.033),
    (3, 0.1, 0.08, -26.5, 0.9535),
    (4, 0.1, 0.08, -17.7, 0.7464),
    (5, 0.087, 0.024, -36.0, 1.033),
    (6, 0.087, -0.004, -35.8, 1.032),
];

/// Seed 001 §3 [X]: shifter travel ±0.08 m, piston stroke ±0.1 m, 2 kn at ≈ 35°.
pub const KMOU_SHIFTER_TRAVEL_M: f64 = 0.08;
pub const KMOU_PISTON_STROKE_M: f64 = 0.1;
pub const KMOU_MAX_SPEED_M_S: f64 = 1.029;

/// Seed 000 Table 3 [T], simulation column: (group, time min, range m, pitch °, F m/J).
pub const TABLE3_SIM: [(u8, f64, f64, f64, f64); 2] =
    [(1, 234.0, 5146.0, 17.0, 0.1204), (2, 287.0, 5635.0, 15.0, 0.1316)];
/// Seed 000 Table 3 [T], sea-trial column.
pub const TABLE3_TRIAL: [(u8, f64, f64, f64, f64); 2] =
    [(1, 238.0, 4930.0, 16.8, 0.1149), (2, 291.0, 5420.0, 14.7, 0.126)];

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
