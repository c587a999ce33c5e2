#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
//! Property tests of the point-to-point laws (textbook §6.1): closed forms of the
//! displacement and the peak accelerations v/t_p, πv/(2t_p), 1.5v/t_p; continuity.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use robocell_motion::{DoubleSAxis, Law, PtpAxis, PtpMove};

fn cfg() -> Config {
    Config {
        cases: 64,
        rng_seed: RngSeed::Fixed(20_261_212),
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(cfg())]

    #[test]
    fn closed_forms(q0 in -3.0f64..3.0, d in -3.0f64..3.0, t in 0.5f64..5.0, fp in 0.05f64..0.6, ft in 0.05f64..0.6,
                    law in prop::sample::select(vec![Law::Trapezoidal, Law::Sinusoidal, Law::Poly414])) {
        let (tp, tt) = (fp * t * 0.8, ft * t * 0.8);
        prop_assume!(tp + tt <= t);
        let a = PtpAxis::new(law, q0, q0 + d, t, tp, tt, 0).unwrap();
        let v = d / (0.5 * tp + (t - tp - tt) + 0.5 * tt);
        prop_assert!((a.cruise_velocity() - v).abs() <= 1e-12 * v.abs().max(1.0));
        // displacement: at the end of each phase
        let e1 = a.eval(tp);
        prop_assert!((e1[0] - (q0 + 0.5 * v * tp)).abs() <= 1e-12 * (1.0 + d.abs()));
        prop_assert!((e1[1] - v).abs() <= 1e-12 * (1.0 + v.abs()));
        let end = a.eval(t * (1.0 - 1e-15));
        prop_assert!((end[0] - (q0 + d)).abs() <= 1e-9 * (1.0 + d.abs()));
        // peaks, by dense sampling of each phase
        let c = law.peak_factor();
        let n = 4000;
        let acc_peak = (0..=n).map(|i| a.eval(tp * i as f64 / n as f64)[2].abs()).fold(0.0, f64::max);
        let want = c * v.abs() / tp;
        prop_assert!((acc_peak - want).abs() <= 1e-6 * want.max(1e-12), "{:?}: {} vs {}", law, acc_peak, want);
        let dec_peak = (0..=n).map(|i| a.eval(t - tt + tt * i as f64 / n as f64)[2].abs()).fold(0.0, f64::max);
        let want = c * v.abs() / tt;
        prop_assert!((dec_peak - want).abs() <= 1e-6 * want.max(1e-12));
        // velocity is continuous everywhere (all three laws); acceleration for the shock-free ones
        for &tk in &[tp, t - tt] {
            let (l, r) = (a.eval(tk - 1e-9), a.eval(tk + 1e-9));
            prop_assert!((l[1] - r[1]).abs() <= 1e-6 * (1.0 + v.abs()));
            if law != Law::Trapezoidal {
                prop_assert!((l[2] - r[2]).abs() <= 1e-5 * (1.0 + want));
            }
        }
    }

    #[test]
    fn minimal_time_binds_and_syncs(d in prop::collection::vec(-2.0f64..2.0, 3), v in prop::collection::vec(0.2f64..3.0, 3),
                                    a in prop::collection::vec(0.2f64..8.0, 3),
                                    law in prop::sample::select(vec![Law::Trapezoidal, Law::Sinusoidal, Law::Poly414])) {
        let q0 = [0.0, 0.5, -0.5];
        let q1: Vec<f64> = (0..3).map(|i| q0[i] + d[i]).collect();
        let m = PtpMove::minimal_time(law, &q0, &q1, &v, &a).unwrap();
        let mut bound = false;
        for (i, ax) in m.axes.iter().enumerate() {
            prop_assert!((ax.duration() - m.duration).abs() <= 1e-12 * m.duration.max(1.0));
            let vv = ax.cruise_velocity().abs();
            let (p, q) = ax.peak_accelerations();
            prop_assert!(vv <= v[i] * (1.0 + 1e-12));
            prop_assert!(p.abs().max(q.abs()) <= a[i] * (1.0 + 1e-12));
            let slowest = (PtpAxis::minimal_time(law, q0[i], q1[i], v[i], a[i], i).unwrap().duration() - m.duration).abs() < 1e-12;
            if slowest && d[i] != 0.0 {
                // the slowest axis sits on a limit
                bound |= (vv / v[i] - 1.0).abs() < 1e-12 || (p.abs() / a[i] - 1.0).abs() < 1e-12;
            }
        }
        prop_assert!(bound || d.iter().all(|x| *x == 0.0));
    }

    #[test]
    fn double_s_in_limits(d in -3.0f64..3.0, v in 0.2f64..3.0, a in 0.2f64..8.0, j in 1.0f64..100.0) {
        let ax = DoubleSAxis::minimal_time(0.1, 0.1 + d, v, a, j, 0).unwrap();
        let t = ax.duration();
        let n = 3000;
        let (mut mv, mut ma) = (0.0f64, 0.0f64);
        for i in 0..=n {
            let e = ax.eval(t * i as f64 / n as f64);
            mv = mv.max(e[1].abs());
            ma = ma.max(e[2].abs());
            prop_assert!(e[3].abs() <= j * (1.0 + 1e-12));
        }
        prop_assert!(mv <= v * (1.0 + 1e-9) && ma <= a * (1.0 + 1e-9));
        prop_assert!((ax.eval(t)[0] - (0.1 + d)).abs() < 1e-12);
        let pre = ax.eval(t * (1.0 - 1e-12));
        prop_assert!((pre[0] - (0.1 + d)).abs() < 1e-8 * (1.0 + d.abs()));
    }
}
