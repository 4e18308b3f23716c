//! `epd-park` in C: the robots' C twins (`epd_<robot>_park_*`, with the
//! supervisor `epd_<robot>_sv_*` inside) return bit for bit what the Rust
//! modules' `park::Parker` returns — the defaults, the inputs at every sample
//! of a run through every mode, the modes, and the refusals — in `double` and
//! in `float`.

use std::os::raw::c_int;

use designer_sim::robot::Vehicle;
use designer_sim::robot::law::{car_pose, trailer_pose, unicycle_pose};
use designer_sim::robot::park::hold;

/// The C side of one robot in one precision: `#[repr(C)]` mirrors of its
/// structs and its park functions.
macro_rules! c_park {
    ($m:ident, $stem:literal, $t:ty, $n:literal, goal { $($goal:ident),* }, params { $($p:ident),* }, $pose:ty) => {
        mod $m {
            use super::*;
            #[repr(C)]
            #[derive(Clone, Copy, Debug, Default, PartialEq)]
            pub struct Limits { pub speed: $t, pub turn: $t, pub tan_steer: $t }
            #[repr(C)]
            #[derive(Clone, Copy, Debug, Default, PartialEq)]
            pub struct Goal { $(pub $goal: $t),* }
            #[repr(C)]
            #[derive(Clone, Copy, Debug, Default, PartialEq)]
            pub struct Config {
                pub limits: Limits,
                pub length_scale: $t,
                pub cruise: c_int,
                pub stop_box: [$t; $n],
                pub window: $t,
                pub progress: $t,
                pub kick_reach: $t,
                pub goal: Goal,
            }
            #[repr(C)]
            #[derive(Clone, Copy, Debug, Default)]
            pub struct Supervisor {
                pub window: $t,
                pub progress: $t,
                pub kick_reach: $t,
                pub stop_level: $t,
                pub stop_box: [$t; $n],
                pub mode: c_int,
                pub target: [$t; $n],
                pub window_start: $t,
                pub window_open: c_int,
                pub elapsed: $t,
                pub kick_direction: $t,
                pub kick_rate: c_int,
                pub kick_from: $t,
                pub kick_distance: $t,
            }
            #[repr(C)]
            #[derive(Clone, Copy, Debug, Default)]
            pub struct Parker { pub config: Config, pub supervisor: Supervisor, pub excursion: $t }
            unsafe extern "C" {
                #[link_name = concat!($stem, "_park_defaults")]
                pub fn defaults($($p: $t,)* c: *mut Config);
                #[link_name = concat!($stem, "_park_init")]
                pub fn init(p: *mut Parker, c: *const Config);
                #[link_name = concat!($stem, "_park_mode")]
                pub fn mode(p: *const Parker) -> c_int;
                #[link_name = concat!($stem, "_park_control")]
                pub fn control(p: *const Parker, q: *const $pose, $($p: $t,)* u: *mut $t) -> c_int;
                #[link_name = concat!($stem, "_park_update")]
                pub fn update(p: *mut Parker, q: *const $pose, $($p: $t,)* dt: $t) -> c_int;
            }
        }
    };
}

c_park!(
    unicycle_d,
    "epd_unicycle",
    f64,
    3,
    goal { x, y, theta, cos_theta, sin_theta },
    params { gamma, beta },
    generated::unicycle::Pose
);
c_park!(
    unicycle_f,
    "epd_unicyclef",
    f32,
    3,
    goal { x, y, theta, cos_theta, sin_theta },
    params { gamma, beta },
    generated::unicycle::single::Pose
);
c_park!(
    car_d,
    "epd_car",
    f64,
    4,
    goal { x, y, cos_theta, sin_theta },
    params { gamma, beta, wheelbase },
    generated::car::Pose
);
c_park!(
    car_f,
    "epd_carf",
    f32,
    4,
    goal { x, y, cos_theta, sin_theta },
    params { gamma, beta, wheelbase },
    generated::car::single::Pose
);
c_park!(
    trailer_d,
    "epd_car_trailer",
    f64,
    5,
    goal { x, y, cos_theta, sin_theta },
    params { gamma, beta, wheelbase, hitch },
    generated::car_trailer::Pose
);
c_park!(
    trailer_f,
    "epd_car_trailerf",
    f32,
    5,
    goal { x, y, cos_theta, sin_theta },
    params { gamma, beta, wheelbase, hitch },
    generated::car_trailer::single::Pose
);

/// Drives the Rust `park::Parker` from `q0` (inputs held for 10 ms, the
/// kinematics integrated in `f64`) and checks the C twin against it at every
/// sample: the same input bits, the same mode. Returns the modes met.
macro_rules! drive {
    ($rs:path, $c:ident, $t:ty, $robot:expr, $q0:expr, $params:expr, ($($p:ident),*), $pose:expr) => {{
        use $rs as rs;
        let robot: Vehicle = $robot;
        let params: rs::Params = $params;
        let rs::Params { $($p,)* .. } = params;
        let config = rs::park::Config::defaults(&params);
        let mut c_config = $c::Config::default();
        unsafe { $c::defaults($($p,)* &mut c_config) };
        // the defaults agree field by field, bit for bit
        assert_eq!(config.limits.speed.to_bits(), c_config.limits.speed.to_bits());
        assert_eq!(config.limits.turn.to_bits(), c_config.limits.turn.to_bits());
        assert_eq!(config.limits.tan_steer.to_bits(), c_config.limits.tan_steer.to_bits());
        assert_eq!(config.stop_box.map(|b| b.to_bits()), c_config.stop_box.map(|b| b.to_bits()));
        assert_eq!((config.window, config.progress, config.kick_reach), (c_config.window, c_config.progress, c_config.kick_reach));
        assert_eq!(c_config.cruise, 1);
        let mut parker = rs::park::Parker::new(config);
        let mut c_parker = $c::Parker::default();
        unsafe { $c::init(&mut c_parker, &c_config) };
        let mut q: Vec<f64> = $q0.to_vec();
        let mut modes = Vec::new();
        for step in 0..12_000 {
            let pose = $pose(&q);
            let u = parker.control(&pose, &params).expect("a pose in the domain");
            let mut cu: [$t; 2] = [0.0; 2];
            let status = unsafe { $c::control(&c_parker, &pose, $($p,)* cu.as_mut_ptr()) };
            assert_eq!(status, 0, "step {step}");
            assert_eq!(u.map(|v| v.to_bits()), cu.map(|v| v.to_bits()), "step {step}: {u:?} vs {cu:?}");
            let mode = parker.mode() as c_int;
            assert_eq!(mode, unsafe { $c::mode(&c_parker) }, "step {step}");
            if modes.last() != Some(&mode) {
                modes.push(mode);
            }
            if mode == 3 {
                break;
            }
            q = hold(robot, &q, [f64::from(u[0]), f64::from(u[1])], 0.01);
            let pose = $pose(&q);
            parker.update(&pose, &params, 0.01).expect("a pose in the domain");
            assert_eq!(unsafe { $c::update(&mut c_parker, &pose, $($p,)* 0.01) }, 0);
        }
        // refusals: the same codes
        let bad = $pose(&q.iter().map(|_| f64::NAN).collect::<Vec<_>>());
        let mut cu: [$t; 2] = [0.0; 2];
        let rust = parker.control(&bad, &params).map(|_| 0).unwrap_or_else(|r| r as c_int);
        assert_eq!(rust, unsafe { $c::control(&c_parker, &bad, $($p,)* cu.as_mut_ptr()) });
        assert_eq!(rust, 1, "a NaN pose is not finite");
        let with_beta = rs::Params { beta: 0.5, ..params };
        let pose = $pose(&q);
        let rust = parker.control(&pose, &with_beta).map(|_| 0).unwrap_or_else(|r| r as c_int);
        let rs::Params { $($p,)* .. } = with_beta;
        assert_eq!(rust, unsafe { $c::control(&c_parker, &pose, $($p,)* cu.as_mut_ptr()) });
        assert_eq!(rust, 3, "epd-park parks at a point: β ≠ 0 is refused");
        let rs::Params { $($p,)* .. } = params;
        assert_eq!(parker.update(&pose, &params, -1.0).map(|_| 0).unwrap_or_else(|r| r as c_int), 3);
        assert_eq!(unsafe { $c::update(&mut c_parker, &pose, $($p,)* -1.0) }, 3, "a negative dt");
        modes
    }};
}

fn unicycle_pose_f(q: &[f64]) -> generated::unicycle::single::Pose {
    let p = unicycle_pose(q);
    generated::unicycle::single::Pose {
        x: p.x as f32,
        y: p.y as f32,
        theta: p.theta as f32,
        cos_theta: p.cos_theta as f32,
        sin_theta: p.sin_theta as f32,
    }
}

fn car_pose_f(q: &[f64]) -> generated::car::single::Pose {
    let p = car_pose(q);
    generated::car::single::Pose {
        x: p.x as f32,
        y: p.y as f32,
        cos_theta: p.cos_theta as f32,
        sin_theta: p.sin_theta as f32,
        cos_phi: p.cos_phi as f32,
        sin_phi: p.sin_phi as f32,
    }
}

fn trailer_pose_f(q: &[f64]) -> generated::car_trailer::single::Pose {
    let p = trailer_pose(q);
    generated::car_trailer::single::Pose {
        x: p.x as f32,
        y: p.y as f32,
        cos_theta: p.cos_theta as f32,
        sin_theta: p.sin_theta as f32,
        cos_phi: p.cos_phi as f32,
        sin_phi: p.sin_phi as f32,
        cos_theta1: p.cos_theta1 as f32,
        sin_theta1: p.sin_theta1 as f32,
    }
}

/// Every start here goes through the escape (kick or approach) before it parks.
#[test]
fn the_c_twins_park_bit_for_bit_as_rust() {
    // the twins compared are the checked-in files (the acceptance crate compiles generated/c)
    for robot in ["unicycle", "car", "car_trailer"] {
        assert!(acceptance::generated_c().join(format!("epd_{robot}.c")).is_file());
    }
    let mut all_modes = std::collections::BTreeSet::new();
    for q0 in [[0.0, 1.0, 0.0], [-1.7552, -0.9589, 0.5]] {
        let p = generated::unicycle::Params { gamma: 1.0, beta: 0.0 };
        all_modes.extend(drive!(
            generated::unicycle,
            unicycle_d,
            f64,
            Vehicle::Unicycle,
            q0,
            p,
            (gamma, beta),
            unicycle_pose
        ));
        let p = generated::unicycle::single::Params { gamma: 1.0, beta: 0.0 };
        all_modes.extend(drive!(
            generated::unicycle::single,
            unicycle_f,
            f32,
            Vehicle::Unicycle,
            q0,
            p,
            (gamma, beta),
            unicycle_pose_f
        ));
    }
    let car = Vehicle::Car { wheelbase: 0.5 };
    for q0 in [[0.0, 1.0, 0.0, 0.0], [1.0, -0.5, 0.3, -0.2]] {
        let p = generated::car::Params { gamma: 1.0, beta: 0.0, wheelbase: 0.5 };
        all_modes.extend(drive!(generated::car, car_d, f64, car, q0, p, (gamma, beta, wheelbase), car_pose));
        let p = generated::car::single::Params { gamma: 1.0, beta: 0.0, wheelbase: 0.5 };
        all_modes.extend(drive!(generated::car::single, car_f, f32, car, q0, p, (gamma, beta, wheelbase), car_pose_f));
    }
    let trailer = Vehicle::CarTrailer { wheelbase: 0.5, hitch: 0.8 };
    for q0 in [[0.8, 1.0, 0.0, 0.0, 0.0], [2.1, -0.98, 0.28, 0.0, 0.55]] {
        let p = generated::car_trailer::Params { gamma: 1.0, beta: 0.0, wheelbase: 0.5, hitch: 0.8 };
        all_modes.extend(drive!(
            generated::car_trailer,
            trailer_d,
            f64,
            trailer,
            q0,
            p,
            (gamma, beta, wheelbase, hitch),
            trailer_pose
        ));
        let p = generated::car_trailer::single::Params { gamma: 1.0, beta: 0.0, wheelbase: 0.5, hitch: 0.8 };
        all_modes.extend(drive!(
            generated::car_trailer::single,
            trailer_f,
            f32,
            trailer,
            q0,
            p,
            (gamma, beta, wheelbase, hitch),
            trailer_pose_f
        ));
    }
    assert_eq!(all_modes.into_iter().collect::<Vec<_>>(), vec![0, 1, 2, 3], "every mode was compared");
}

unsafe extern "C" {
    fn epd_limits_time_scale(u: *const f64, limits: *const f64, m: c_int, cruise: c_int) -> f64;
    fn epd_limits_limited(u: *const f64, limits: *const f64, m: c_int, cruise: c_int, out: *mut f64);
    fn epd_limitsf_time_scale(u: *const f32, limits: *const f32, m: c_int, cruise: c_int) -> f32;
}

/// The input-limited law (`generated::limits`, `epd_limits{,f}`): what the
/// checked-in files are, what they compute, and the C twins bit for bit.
#[test]
fn the_limited_law_is_the_designer_s_and_its_c_twin_agrees() {
    use generated::limits::{Scaling, limited, time_scale};
    use rand::{Rng, SeedableRng};
    // the checked-in files are what `designer limits` writes
    let rust = designer::internal::codegen::limits::rust().expect("renders");
    assert_eq!(std::fs::read_to_string(acceptance::generated_src().join("limits.rs")).unwrap(), rust);
    for f in designer::internal::codegen::limits::c_files().expect("renders") {
        assert_eq!(std::fs::read_to_string(acceptance::generated_c().join(&f.name)).unwrap(), f.text, "{}", f.name);
    }
    let mut rng = rand::rngs::StdRng::seed_from_u64(21);
    for _ in 0..2000 {
        let u: [f64; 3] =
            std::array::from_fn(|_| rng.random_range(-5.0..5.0) * if rng.random_bool(0.1) { 0.0 } else { 1.0 });
        let lim: [f64; 3] = std::array::from_fn(|_| rng.random_range(0.1..3.0));
        for (scaling, cruise) in [(Scaling::Saturate, 0), (Scaling::Cruise, 1)] {
            let s = time_scale(&u, &lim, scaling);
            let c = unsafe { epd_limits_time_scale(u.as_ptr(), lim.as_ptr(), 3, cruise) };
            assert_eq!(s.to_bits(), c.to_bits());
            let mut out = [0.0; 3];
            unsafe { epd_limits_limited(u.as_ptr(), lim.as_ptr(), 3, cruise, out.as_mut_ptr()) };
            let l = limited(u, &lim, scaling);
            assert_eq!(l.map(f64::to_bits), out.map(f64::to_bits));
            let uf = u.map(|v| v as f32);
            let lf = lim.map(|v| v as f32);
            let sf = generated::limits::single::time_scale(
                &uf,
                &lf,
                if cruise == 1 {
                    generated::limits::single::Scaling::Cruise
                } else {
                    generated::limits::single::Scaling::Saturate
                },
            );
            assert_eq!(sf.to_bits(), unsafe { epd_limitsf_time_scale(uf.as_ptr(), lf.as_ptr(), 3, cruise) }.to_bits());
            // inside the limits; saturate leaves a law inside them unchanged; cruise rides one
            assert!(l.iter().zip(&lim).all(|(v, m)| v.abs() <= m * (1.0 + 1e-15)));
            let inside = u.iter().zip(&lim).all(|(v, m)| v.abs() <= *m);
            if scaling == Scaling::Saturate && inside {
                assert_eq!(l, u);
            }
            if scaling == Scaling::Cruise && u.iter().any(|v| *v != 0.0) {
                assert!(l.iter().zip(&lim).any(|(v, m)| (v.abs() - m).abs() <= 1e-12 * m), "{l:?} {lim:?}");
                assert!(s > 0.0);
            }
        }
    }
    assert_eq!(time_scale(&[0.0, 0.0], &[1.0, 1.0], Scaling::Cruise), 0.0, "stopped where u = 0");
    assert!(time_scale(&[f64::NAN, 0.0], &[1.0, 1.0], Scaling::Saturate).is_nan(), "a NaN is not hidden");
}
