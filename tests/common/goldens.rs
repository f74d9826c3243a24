//! Each golden's limits on lavapipe, where the goldens are recorded: how far (FLIP mean,
//! 95th percentile) a render may stray from it before the test fails.
//!
//! Twice the spread between two runs of the same commit, where there is one. Measured for
//! every golden at e604a14 (2026-12-25, llvmpipe, Mesa 22.3.6, LLVM 15.0.6, 2 cores): two
//! runs, and a run with `LP_NUM_THREADS=1` against them, rendered every golden
//! byte-identical (FLIP mean and p95 0.00000), and so did the build before this table
//! (7af5740). With no spread to double, each golden takes [`FLOOR`]: an allowance, not
//! measured here, for rounding in another CPU's llvmpipe (other vector units, fused
//! multiply-adds), and a tenth of the FLIP mean 0.003–0.005 that the reviewed look changes
//! of 2026-12-24 made, so that every change of look is blessed and reviewed
//! (`AFROHAIR_UPDATE_GOLDENS=1` shows how much it changed).

/// Mean and p95 a golden with no measured spread allows.
const FLOOR: (f32, f32) = (0.0005, 0.01);

/// (golden, FLIP mean at most, p95 at most), each with the spread measured above: 0.
pub const LIMITS: &[(&str, f32, f32)] = &[
    ("bantu-knots", FLOOR.0, FLOOR.1),
    ("braided-ponytail", FLOOR.0, FLOOR.1),
    ("braids", FLOOR.0, FLOOR.1),
    ("cornrows", FLOOR.0, FLOOR.1),
    ("fig6a-lambert-phong", FLOOR.0, FLOOR.1),
    ("fig6b-hair-model", FLOOR.0, FLOOR.1),
    ("fig6c-shadows", FLOOR.0, FLOOR.1),
    ("fig7a-unlit", FLOOR.0, FLOOR.1),
    ("fig7b-self-shadow", FLOOR.0, FLOOR.1),
    ("fig7c-full", FLOOR.0, FLOOR.1),
    ("finger-coils", FLOOR.0, FLOOR.1),
    ("flat-twists", FLOOR.0, FLOOR.1),
    ("fulani-braids", FLOOR.0, FLOOR.1),
    ("jumbo-braids", FLOOR.0, FLOOR.1),
    ("knotless-braids", FLOOR.0, FLOOR.1),
    ("loc-updo", FLOOR.0, FLOOR.1),
    ("locs", FLOOR.0, FLOOR.1),
    ("senegalese-twists", FLOOR.0, FLOOR.1),
    ("straight", FLOOR.0, FLOOR.1),
    ("twists", FLOOR.0, FLOOR.1),
];
