#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::needless_range_loop
)]
//! Property tests of the spline solver, extrema and time scaling.
//! Fixed seeds: every run sees the same instances.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use robocell_motion::limits::{self, Limits};
use robocell_motion::spline::{free_interior_degrees, through_points_degrees};
use robocell_motion::time_scaling::{ratio, scale_to_limits};
use robocell_motion::{family_spec, poly, ScaleMode, Spline, SplineSpec};

fn cfg(cases: u32) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(20261212),
        failure_persistence: None,
        ..Config::default()
    }
}

fn rel(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / scale.max(1e-300)
}

/// Check boundary conditions, prescribed knots and C2 continuity in real time.
fn assert_conditions(sp: &Spline) {
    let spec = sp.spec().clone();
    let m = sp.n_segments();
    let n = sp.n_joints();
    // scale of the values for relative error
    let qs: f64 = spec
        .knots
        .iter()
        .flatten()
        .flatten()
        .map(|x| x.abs())
        .fold(1e-3, f64::max);
    let h_min = spec
        .times
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    let vs = qs / h_min;
    let as_ = vs / h_min;
    for j in 0..n {
        // evaluate each segment's polynomial at its own ends (not via eval at a knot, which picks one side)
        let end_val = |seg: usize, r: usize, at_end: bool| {
            let c = sp.coefficients(seg, j, false);
            let h = spec.times[seg + 1] - spec.times[seg];
            poly::eval_derivative(&c, r, if at_end { h } else { 0.0 })
        };
        let k0 = spec.knots[0].as_ref().unwrap()[j];
        assert!(rel(end_val(0, 0, false), k0, qs) < 1e-9);
        assert!(rel(end_val(0, 1, false), spec.start_qd.as_ref().unwrap()[j], vs) < 1e-9);
        assert!(
            rel(
                end_val(0, 2, false),
                spec.start_qdd.as_ref().unwrap()[j],
                as_
            ) < 1e-9
        );
        let km = spec.knots[m].as_ref().unwrap()[j];
        assert!(rel(end_val(m - 1, 0, true), km, qs) < 1e-9);
        assert!(
            rel(
                end_val(m - 1, 1, true),
                spec.end_qd.as_ref().unwrap()[j],
                vs
            ) < 1e-9
        );
        assert!(
            rel(
                end_val(m - 1, 2, true),
                spec.end_qdd.as_ref().unwrap()[j],
                as_
            ) < 1e-9
        );
        for k in 1..m {
            for (r, s) in [(0, qs), (1, vs), (2, as_)] {
                let (l, rr) = (end_val(k - 1, r, true), end_val(k, r, false));
                assert!(
                    rel(l, rr, s) < 1e-9,
                    "joint {j} knot {k} order {r}: {l} vs {rr}"
                );
            }
            if let Some(q) = &spec.knots[k] {
                assert!(rel(end_val(k, 0, false), q[j], qs) < 1e-9);
            }
        }
        for v in &spec.via {
            let [q, ..] = sp.eval(v.time);
            assert!(rel(q[j], v.q[j], qs) < 1e-9);
        }
    }
}

fn times_strategy(m: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(0.2f64..3.0, m).prop_map(|d| {
        let mut t = vec![0.5];
        for x in d {
            let last = *t.last().unwrap();
            t.push(last + x);
        }
        t
    })
}

fn points_strategy(rows: usize, n: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop::collection::vec(prop::collection::vec(-3.0f64..3.0, n), rows)
}

proptest! {
    #![proptest_config(cfg(48))]

    #[test]
    fn three_segment_families((t, p) in (times_strategy(3), points_strategy(4, 3)),
                              fam in prop::sample::select(vec!["4-3-4", "3-5-3", "5-2-4", "4-2-5"])) {
        let sp = Spline::plan(family_spec(fam, &t, &p).unwrap()).unwrap();
        assert_conditions(&sp);
    }

    #[test]
    fn five_segment_free((t, p) in (times_strategy(5), points_strategy(4, 2))) {
        let spec = family_spec("3-3-3-3-3", &t, &p).unwrap();
        prop_assert_eq!(spec.counts(), (20, 20));
        let sp = Spline::plan(spec).unwrap();
        assert_conditions(&sp);
    }

    #[test]
    fn m_segment_families(m in 3usize..9, seed in 0u64..1000) {
        // deterministic instance from the seed
        let mut x = seed as f64 * 0.618;
        let mut next = || { x = (x * 9301.0 + 49297.0) % 233280.0; x / 233280.0 };
        let mut t = vec![0.0];
        for _ in 0..m { let l = *t.last().unwrap(); t.push(l + 0.3 + 2.0 * next()); }
        let through: Vec<Vec<f64>> = (0..=m).map(|_| vec![4.0 * next() - 2.0, 4.0 * next() - 2.0]).collect();
        let sp = Spline::plan(family_spec("through", &t, &through).unwrap()).unwrap();
        prop_assert_eq!(sp.spec().degrees.iter().sum::<usize>(), 2 + 3 * m);
        assert_conditions(&sp);
        let four = vec![through[0].clone(), through[1].clone(), through[m - 1].clone(), through[m].clone()];
        let spec = family_spec("free", &t, &four).unwrap();
        prop_assert_eq!(spec.degrees.iter().sum::<usize>(), 5 + 2 * m);
        prop_assert_eq!(spec.degrees.clone(), free_interior_degrees(m));
        let sp = Spline::plan(spec).unwrap();
        assert_conditions(&sp);
    }

    #[test]
    fn nonzero_boundary_conditions((t, p) in (times_strategy(3), points_strategy(4, 2)),
                                   bc in prop::collection::vec(-2.0f64..2.0, 8)) {
        let mut spec = family_spec("4-3-4", &t, &p).unwrap();
        spec.start_qd = Some(bc[0..2].to_vec());
        spec.start_qdd = Some(bc[2..4].to_vec());
        spec.end_qd = Some(bc[4..6].to_vec());
        spec.end_qdd = Some(bc[6..8].to_vec());
        assert_conditions(&Spline::plan(spec).unwrap());
    }

    #[test]
    fn seventh_degree((t, p) in (times_strategy(3), points_strategy(4, 3))) {
        let sp = Spline::plan(family_spec("7", &t, &p).unwrap()).unwrap();
        for j in 0..3 {
            let c = sp.coefficients(0, j, false);
            prop_assert_eq!(c.len(), 8);
            prop_assert!(rel(c[0], p[0][j], 1.0) < 1e-12);
            prop_assert!(c[1].abs() < 1e-9 && c[2].abs() < 1e-9, "a1 = {}, a2 = {}", c[1], c[2]);
        }
        assert_conditions(&sp);
    }

    #[test]
    fn extrema_never_below_dense_sampling((t5, t3, p) in (times_strategy(5), times_strategy(3), points_strategy(4, 2)),
                                         fam in prop::sample::select(vec!["3-3-3-3-3", "7", "4-3-4", "3-5-3", "5-2-4", "4-2-5"])) {
        let t = if fam == "3-3-3-3-3" { t5 } else { t3 };
        let sp = Spline::plan(family_spec(fam, &t, &p).unwrap()).unwrap();
        let ex = limits::extrema(&sp);
        for e in &ex {
            let (t0, t1) = (sp.times()[e.segment], sp.times()[e.segment + 1]);
            let c = {
                let mut c = sp.coefficients(e.segment, e.joint, false);
                for _ in 0..e.quantity.order() { c = poly::derivative(&c); }
                if c.is_empty() { c.push(0.0) }
                c
            };
            let mut smax = f64::MIN;
            let mut smin = f64::MAX;
            for i in 0..=4000 {
                let v = poly::eval(&c, (t1 - t0) * i as f64 / 4000.0);
                smax = smax.max(v);
                smin = smin.min(v);
            }
            let scale = smax.abs().max(smin.abs()).max(1e-12);
            prop_assert!(e.max >= smax - 1e-12 * scale, "max {} below sampled {}", e.max, smax);
            prop_assert!(e.min <= smin + 1e-12 * scale, "min {} above sampled {}", e.min, smin);
            // and the reported value is attained at the reported time
            prop_assert!(rel(poly::eval(&c, e.t_max - t0), e.max, scale) < 1e-12);
            // exact is not far above sampled (4000 samples of a cubic/quartic)
            prop_assert!(e.max - smax <= 1e-4 * scale);
        }
    }

    #[test]
    fn uniform_scaling_lands_on_binding_limit((t, p) in (times_strategy(3), points_strategy(4, 3)),
                                              v in 0.3f64..3.0, a in 0.3f64..5.0) {
        let sp = Spline::plan(family_spec("4-3-4", &t, &p).unwrap()).unwrap();
        let (vm, am) = (vec![v, 1.3 * v, 0.7 * v], vec![a, 0.8 * a, 1.5 * a]);
        let s = scale_to_limits(&sp, &vm, &am, ScaleMode::Uniform).unwrap();
        prop_assert!((ratio(&s, &vm, &am) - 1.0).abs() < 1e-9, "ratio {}", ratio(&s, &vm, &am));
        let lim = Limits { qd_max: Some(vm.clone()), qdd_max: Some(am.clone()), ..Limits::default() };
        let viol = limits::check(&s, &lim).unwrap();
        prop_assert!(viol.iter().all(|x| (x.value.abs() / x.limit.abs() - 1.0) < 1e-9));
        // positions at the knots are kept
        for (k, q) in s.spec().knots.iter().enumerate() {
            prop_assert_eq!(q, &sp.spec().knots[k]);
        }
    }

    #[test]
    fn per_segment_scaling_is_not_slower_and_binds((t, p) in (times_strategy(3), points_strategy(4, 2))) {
        let sp = Spline::plan(family_spec("4-3-4", &t, &p).unwrap()).unwrap();
        let (vm, am) = (vec![1.0, 1.5], vec![2.0, 3.0]);
        let u = scale_to_limits(&sp, &vm, &am, ScaleMode::Uniform).unwrap();
        let s = scale_to_limits(&sp, &vm, &am, ScaleMode::PerSegment).unwrap();
        prop_assert!(s.duration() <= u.duration() * (1.0 + 1e-12));
        let r = ratio(&s, &vm, &am);
        prop_assert!(r <= 1.0 && r > 1.0 - 1e-6, "ratio {}", r); // each segment to 1e-7 of its duration
    }

    #[test]
    fn per_segment_scaling_takes_a_move_and_its_reverse_in_one_time(
        (t, p) in (times_strategy(3), points_strategy(4, 2))
    ) {
        // the reverse move: points in reverse order, segment durations in reverse order
        let mut rt = vec![t[0]];
        for k in (0..t.len() - 1).rev() {
            let last = *rt.last().unwrap();
            rt.push(last + (t[k + 1] - t[k]));
        }
        let rp: Vec<Vec<f64>> = p.iter().rev().cloned().collect();
        let (vm, am) = (vec![1.0, 1.5], vec![2.0, 3.0]);
        let fw = Spline::plan(family_spec("4-3-4", &t, &p).unwrap()).unwrap();
        let bw = Spline::plan(family_spec("4-3-4", &rt, &rp).unwrap()).unwrap();
        let a = scale_to_limits(&fw, &vm, &am, ScaleMode::PerSegment).unwrap().duration();
        let b = scale_to_limits(&bw, &vm, &am, ScaleMode::PerSegment).unwrap().duration();
        prop_assert!((a - b).abs() <= 1e-6 * a.max(b), "forward {} s, reverse {} s", a, b);
    }
}

#[test]
fn conveyor_boundary_velocity_scaling_binds() {
    let p = vec![vec![0.0], vec![0.2], vec![1.0], vec![1.2]];
    let mut spec = family_spec("4-3-4", &[0.0, 0.5, 1.5, 2.0], &p).unwrap();
    spec.start_qd = Some(vec![0.3]);
    let sp = Spline::plan(spec).unwrap();
    let s = scale_to_limits(&sp, &[1.0], &[2.0], ScaleMode::Uniform).unwrap();
    assert!((ratio(&s, &[1.0], &[2.0]) - 1.0).abs() < 1e-9);
    let [_, qd, ..] = s.eval(0.0);
    assert!(
        (qd[0] - 0.3).abs() < 1e-12,
        "the conveyor velocity is kept: {}",
        qd[0]
    );
}

/// Regression (textbook §15.3): with unequal durations the textbook's normalised-time
/// continuity (dq/dτ equal across a join) is wrong; the solver must be C1/C2 in real time.
#[test]
fn unequal_durations_are_c2_in_real_time() {
    let t = [0.0, 0.3, 2.3, 2.5]; // durations 0.3, 2.0, 0.2
    let p = vec![vec![0.0], vec![0.1], vec![1.4], vec![1.5]];
    let sp = Spline::plan(family_spec("4-3-4", &t, &p).unwrap()).unwrap();
    for k in [1usize, 2] {
        let eps = 1e-9;
        let [_, vl, al, _] = sp.eval(t[k] - eps);
        let [_, vr, ar, _] = sp.eval(t[k] + eps);
        assert!(
            (vl[0] - vr[0]).abs() < 1e-6,
            "velocity jumps at knot {k}: {} vs {}",
            vl[0],
            vr[0]
        );
        assert!(
            (al[0] - ar[0]).abs() < 1e-5,
            "acceleration jumps at knot {k}: {} vs {}",
            al[0],
            ar[0]
        );
    }
    // the normalised-time derivative is NOT continuous here (it would be with the textbook's shortcut)
    let a = sp.coefficients(0, 0, true);
    let b = sp.coefficients(1, 0, true);
    let dtau_left: f64 = (1..a.len()).map(|k| k as f64 * a[k]).sum();
    assert!((dtau_left - b[1]).abs() > 1e-3);
}

#[test]
fn textbook_434_zero_coefficients() {
    // a0 = q_H, a1 = a2 = 0, b0 = q_Y, c0 = q_П (§15.3)
    let p = vec![vec![0.5], vec![0.7], vec![1.9], vec![2.0]];
    let sp = Spline::plan(family_spec("4-3-4", &[0.0, 1.0, 2.0, 3.0], &p).unwrap()).unwrap();
    let a = sp.coefficients(0, 0, true);
    assert!((a[0] - 0.5).abs() < 1e-14 && a[1].abs() < 1e-14 && a[2].abs() < 1e-14);
    assert!((sp.coefficients(1, 0, true)[0] - 0.7).abs() < 1e-14);
    assert!((sp.coefficients(2, 0, true)[0] - 1.9).abs() < 1e-14);
    // equal durations: the textbook's 9-equation system (with 2c2 for 2c1) holds
    let b = sp.coefficients(1, 0, true);
    let c = sp.coefficients(2, 0, true);
    assert!((4.0 * a[4] + 3.0 * a[3] - b[1]).abs() < 1e-12);
    assert!((12.0 * a[4] + 6.0 * a[3] - 2.0 * b[2]).abs() < 1e-12);
    assert!((6.0 * b[3] + 2.0 * b[2] - 2.0 * c[2]).abs() < 1e-12);
}

#[test]
fn singular_and_non_square_systems_say_what_to_change() {
    let p = vec![vec![0.0], vec![1.0], vec![2.0], vec![3.0]];
    let e = Spline::plan(family_spec("3-3-3", &[0.0, 1.0, 2.0, 3.0], &p).unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("14 conditions but 12 coefficients") && e.contains("raise the degree sum by 2"),
        "{e}"
    );
    // 6-1-4: square (14 = 7+2+5) but a line cannot meet position, velocity and acceleration continuity
    let e = Spline::plan(family_spec("6-1-4", &[0.0, 1.0, 2.0, 3.0], &p).unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("singular")
            && e.contains("acceleration at the end")
            && e.contains("segment 2 (degree 4)"),
        "{e}"
    );
    let s = SplineSpec {
        times: vec![0.0, 1.0, 0.5],
        ..family_spec("4-4", &[0.0, 1.0, 2.0], &p[..3]).unwrap()
    };
    let e = Spline::plan(s).unwrap_err().to_string();
    assert!(
        e.contains("times must increase strictly: times[2] = 0.5"),
        "{e}"
    );
}

#[test]
fn through_degrees() {
    assert_eq!(through_points_degrees(4), vec![4, 3, 3, 4]);
    assert_eq!(through_points_degrees(5).iter().sum::<usize>(), 17);
}

#[test]
fn sample_columns_matches_eval() {
    let p = vec![
        vec![0.0, 1.0],
        vec![0.1, 0.9],
        vec![1.0, -0.5],
        vec![1.1, -0.6],
    ];
    let sp = Spline::plan(family_spec("3-3-3-3-3", &[0.0, 0.3, 0.9, 1.5, 2.1, 2.4], &p).unwrap())
        .unwrap();
    // unsorted, out-of-range and knot times included
    let t = [-1.0, 0.0, 0.3, 0.2, 2.4, 3.0, 1.5, 0.9, 1.2, 0.31];
    for orders in 1..=4 {
        let mut out = vec![Vec::new(); orders];
        sp.sample_columns(&t, &mut out);
        for (i, &ti) in t.iter().enumerate() {
            let e = sp.eval(ti);
            for r in 0..orders {
                for j in 0..2 {
                    let v = out[r][j * t.len() + i];
                    assert!(
                        (v - e[r][j]).abs() <= 1e-12 * (1.0 + e[r][j].abs()),
                        "r{r} j{j} t{ti}: {v} vs {}",
                        e[r][j]
                    );
                }
            }
        }
    }
}

#[test]
fn low_degree_segments_are_errors_not_panics() {
    for fam in ["0-5-5", "5-5-0", "1-1-1", "0", "2-0-2"] {
        let m = fam.split('-').count();
        let t: Vec<f64> = (0..=m).map(|i| i as f64).collect();
        let p: Vec<Vec<f64>> = (0..=m).map(|i| vec![i as f64]).collect();
        let r = Spline::plan(family_spec(fam, &t, &p).unwrap());
        assert!(r.is_err(), "{fam}");
    }
}
