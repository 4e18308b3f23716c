//! The basin classification against long direct integrations: the reduced
//! slow model and the n = 4 proofs must agree with the direct integration
//! wherever that decides, and a run the direct integration shows stuck with
//! `Hs` bounded away from 0 is never called *target*.

use designer_sim::{Class, Evidence, Horizon, Setup, classify, classify_direct};

fn e4(x4: f64, t_end: f64) -> Setup {
    Setup::epd(0.5, 0.5, &[0.5, 1.0, 0.1, x4], t_end)
}

/// Runs decided by the reduced model (or proven, with the time estimated by
/// it) are also decided by a direct integration to 1e12, with the same class,
/// and for the target at a time the estimate matches within 10 % (measured: 3–4 %, the
/// quasi-steady approximation's bias).
#[test]
fn the_reduced_model_agrees_with_direct_integration() {
    let h = Horizon::default();
    let mut reduced = 0;
    for x4 in [0.93, 0.95, 0.97, 1.0068, 1.008] {
        let v = classify(&e4(x4, 1e9), &h).unwrap();
        let d = classify_direct(&e4(x4, 1e12), &h).unwrap();
        assert_ne!(d.class, Class::Undecided, "x4(0) = {x4}: the direct run decides: {}", d.line());
        assert_eq!(v.class, d.class, "x4(0) = {x4}: {} against direct {}", v.line(), d.line());
        let estimated = matches!(v.evidence, Evidence::Reduced { .. } | Evidence::Proof { estimate: Some(_), .. });
        reduced += usize::from(estimated);
        if v.class == Class::Asymptotic && estimated {
            assert!((v.t / d.t - 1.0).abs() < 0.1, "x4(0) = {x4}: estimated t = {}, direct t = {}", v.t, d.t);
        }
    }
    assert!(reduced >= 3, "the reduced model was used for most of these runs ({reduced})");
}

/// Runs past the asymptotic boundary keep `Hs` well above the target
/// tolerance, nearly constant over the last tenth of a direct integration to
/// 1e6; the classification never calls them target (nor asymptotic).
#[test]
fn a_run_stuck_away_from_the_target_is_never_called_target() {
    let h = Horizon::default();
    for x4 in [1.0068, 1.01, 1.05, 1.2, 2.0] {
        let mut long = e4(x4, 1e6);
        long.dt_out = 1e4;
        let run = long.run().unwrap();
        assert!(run.summary.stop.is_none(), "{:?}", run.summary.stop);
        let rows = run.trajectory.samples;
        let hs = |i: usize| {
            0.5 * rows[i].x.iter().enumerate().filter(|(k, _)| *k != 2).map(|(_, v)| v * v).sum::<f64>() - 0.5
        };
        let (before, last) = (hs(rows.len() - 11), hs(rows.len() - 1));
        assert!(last > 2.0 * h.criteria.target_tol, "x4(0) = {x4}: Hs(1e6) = {last}");
        assert!(last > 0.5 * before, "x4(0) = {x4}: Hs from {before} at 9e5 to {last} at 1e6: stuck");
        let v = classify(&e4(x4, 1e9), &h).unwrap();
        assert!(!v.class.reaches(), "x4(0) = {x4}: {}", v.line());
    }
}
