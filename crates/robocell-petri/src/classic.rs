//! Generators of classic nets with known behaviour, used by tests and benchmarks.
//!
//! - dining philosophers (Dijkstra): philosopher i takes the left fork, then the
//!   right one, eats and puts both back. Places per philosopher: think_i, hasleft_i,
//!   eat_i, fork_i (4N places). Exactly one deadlock: everyone holds the left fork.
//! - mutual exclusion of n processes around one lock;
//! - a producer/consumer bounded buffer of capacity k (places as complementary pairs);
//! - a k-machine cell: one robot loads and unloads k machines in any order.

use crate::error::{PetriError, Result};
use crate::net::{ArcKind, Net, NetBuilder};

/// Largest size parameter of a generated net (docs/limits.md): 100 000 machines,
/// philosophers or processes already give nets of several hundred thousand nodes.
pub const MAX_CLASSIC_SIZE: usize = 100_000;

/// Refuse a size before any node is allocated, with the places it would need.
fn check_size(what: &str, n: usize, places_each: usize) -> Result<()> {
    if n > MAX_CLASSIC_SIZE {
        return Err(PetriError::Input(format!(
            "{what} of size {n} would need {} places; the limit is size {MAX_CLASSIC_SIZE}",
            n.saturating_mul(places_each)
        )));
    }
    Ok(())
}

fn arcs(b: &mut NetBuilder, t: &str, inputs: &[&str], outputs: &[&str]) -> Result<()> {
    for p in inputs {
        b.arc(p, t, 1, ArcKind::Normal)?;
    }
    for p in outputs {
        b.arc(t, p, 1, ArcKind::Normal)?;
    }
    Ok(())
}

/// Dining philosophers with n ≥ 2 seats (left fork first).
pub fn dining_philosophers(n: usize) -> Result<Net> {
    check_size("dining philosophers", n, 4)?;
    let mut b = NetBuilder::new(format!("philosophers_{n}"));
    b.describe(format!(
        "{n} dining philosophers; each takes the left fork, then the right one"
    ));
    for i in 0..n {
        b.place(&format!("think{i}"), 1)?;
        b.place(&format!("hasleft{i}"), 0)?;
        b.place(&format!("eat{i}"), 0)?;
        b.place(&format!("fork{i}"), 1)?;
    }
    for i in 0..n {
        let j = (i + 1) % n;
        let (think, left, eat) = (
            format!("think{i}"),
            format!("hasleft{i}"),
            format!("eat{i}"),
        );
        let (fl, fr) = (format!("fork{i}"), format!("fork{j}"));
        let tl = format!("takeleft{i}");
        let tr = format!("takeright{i}");
        let rel = format!("release{i}");
        b.transition(&tl, 1.0)?;
        b.transition(&tr, 1.0)?;
        b.transition(&rel, 1.0)?;
        arcs(&mut b, &tl, &[&think, &fl], &[&left])?;
        arcs(&mut b, &tr, &[&left, &fr], &[&eat])?;
        arcs(&mut b, &rel, &[&eat], &[&think, &fl, &fr])?;
    }
    b.build()
}

/// Mutual exclusion of n processes (idle_i, crit_i, one lock).
pub fn mutex(n: usize) -> Result<Net> {
    check_size("a mutex", n, 3)?;
    let mut b = NetBuilder::new(format!("mutex_{n}"));
    b.describe(format!("{n} processes share one critical section"));
    b.place("lock", 1)?;
    for i in 0..n {
        b.place(&format!("idle{i}"), 1)?;
        b.place(&format!("crit{i}"), 0)?;
        b.transition(&format!("enter{i}"), 1.0)?;
        b.transition(&format!("leave{i}"), 1.0)?;
        arcs(
            &mut b,
            &format!("enter{i}"),
            &[&format!("idle{i}"), "lock"],
            &[&format!("crit{i}")],
        )?;
        arcs(
            &mut b,
            &format!("leave{i}"),
            &[&format!("crit{i}")],
            &[&format!("idle{i}"), "lock"],
        )?;
    }
    b.build()
}

/// Producer/consumer with a buffer of k slots (`full` + `empty` = k).
pub fn bounded_buffer(k: u32) -> Result<Net> {
    check_size("a bounded buffer", k as usize, 2)?;
    let mut b = NetBuilder::new(format!("buffer_{k}"));
    b.describe(format!("one producer, one consumer, a buffer of {k} slots"));
    b.place("ready_to_produce", 1)?;
    b.place("ready_to_put", 0)?;
    b.place("full", 0)?;
    b.place("empty", k)?;
    b.place("ready_to_take", 1)?;
    b.place("ready_to_consume", 0)?;
    for t in ["produce", "put", "take", "consume"] {
        b.transition(t, 1.0)?;
    }
    arcs(&mut b, "produce", &["ready_to_produce"], &["ready_to_put"])?;
    arcs(
        &mut b,
        "put",
        &["ready_to_put", "empty"],
        &["ready_to_produce", "full"],
    )?;
    arcs(
        &mut b,
        "take",
        &["ready_to_take", "full"],
        &["ready_to_consume", "empty"],
    )?;
    arcs(&mut b, "consume", &["ready_to_consume"], &["ready_to_take"])?;
    b.build()
}

/// A cell of k machines served by one robot in any order. Per machine i: places
/// idle_i (1 token), working_i, done_i; transitions load_i (robot takes a blank from
/// the unbounded input and loads machine i), finish_i, unload_i (robot puts the part
/// into the output). Reachable markings: 2·3^k − 2^k… (counted by the tests).
pub fn k_machine_cell(k: usize, load_s: f64, process_s: f64, unload_s: f64) -> Result<Net> {
    check_size("a machine cell", k, 3)?;
    let mut b = NetBuilder::new(format!("cell_{k}_machines"));
    b.describe(format!("one robot serving {k} machines in any order"));
    b.place("robot_free", 1)?;
    for i in 0..k {
        b.place(&format!("idle{i}"), 1)?;
        b.place(&format!("working{i}"), 0)?;
        b.place(&format!("done{i}"), 0)?;
    }
    for i in 0..k {
        let (l, f, u) = (
            format!("load{i}"),
            format!("finish{i}"),
            format!("unload{i}"),
        );
        b.transition(&l, load_s)?;
        b.transition(&f, process_s)?;
        b.transition(&u, unload_s)?;
        arcs(
            &mut b,
            &l,
            &["robot_free", &format!("idle{i}")],
            &["robot_free", &format!("working{i}")],
        )?;
        arcs(
            &mut b,
            &f,
            &[&format!("working{i}")],
            &[&format!("done{i}")],
        )?;
        arcs(
            &mut b,
            &u,
            &["robot_free", &format!("done{i}")],
            &["robot_free", &format!("idle{i}")],
        )?;
    }
    b.build()
}

/// A token ring of n ≥ 2 stations (the kind of net of the Model Checking Contest's
/// TokenRing/mutual-exclusion families): station i is idle_i, want_i or crit_i; one
/// token travels the ring (tok_i). ask_i: idle_i → want_i; enter_i: want_i + tok_i →
/// crit_i; leave_i: crit_i → idle_i + tok_i; pass_i: tok_i → tok_{i+1} while station i
/// is idle (a self-loop on idle_i). Live and safe; 3n·2ⁿ⁻¹ reachable markings (the
/// token's holder i is idle, waiting or critical; each other station idle or waiting).
/// n + 1 minimal P-semiflows (each station; the token with the critical sections) and
/// n + 1 minimal T-semiflows (each station's ask-enter-leave; the token's round).
pub fn token_ring(n: usize) -> Result<Net> {
    let mut b = NetBuilder::new(format!("token_ring_{n}"));
    b.describe(format!("{n} stations pass one token around a ring"));
    for i in 0..n {
        b.place(&format!("idle{i}"), 1)?;
        b.place(&format!("want{i}"), 0)?;
        b.place(&format!("crit{i}"), 0)?;
        b.place(&format!("tok{i}"), u32::from(i == 0))?;
    }
    for i in 0..n {
        let j = (i + 1) % n;
        let (idle, want, crit) = (format!("idle{i}"), format!("want{i}"), format!("crit{i}"));
        let (tok, next) = (format!("tok{i}"), format!("tok{j}"));
        for t in ["ask", "enter", "leave", "pass"] {
            b.transition(&format!("{t}{i}"), 1.0)?;
        }
        arcs(&mut b, &format!("ask{i}"), &[&idle], &[&want])?;
        arcs(&mut b, &format!("enter{i}"), &[&want, &tok], &[&crit])?;
        arcs(&mut b, &format!("leave{i}"), &[&crit], &[&idle, &tok])?;
        arcs(&mut b, &format!("pass{i}"), &[&tok, &idle], &[&next, &idle])?;
    }
    b.build()
}

/// A ring of n ≥ 2 stages whose transition t_i moves the two tokens of a_i and b_i to
/// a_{i+1} and b_{i+1}. n reachable markings, but 2ⁿ minimal P-semiflows (one place of
/// every pair) and a P-invariant basis of n + 1 vectors: the net on which the Farkas
/// enumeration explodes and the basis does not.
pub fn pair_ring(n: usize) -> Result<Net> {
    let mut b = NetBuilder::new(format!("pair_ring_{n}"));
    b.describe(format!(
        "{n} stages, two tokens moved together: 2^{n} minimal P-semiflows"
    ));
    for i in 0..n {
        b.place(&format!("a{i}"), u32::from(i == 0))?;
        b.place(&format!("b{i}"), u32::from(i == 0))?;
    }
    for i in 0..n {
        let j = (i + 1) % n;
        b.transition(&format!("t{i}"), 1.0)?;
        arcs(
            &mut b,
            &format!("t{i}"),
            &[&format!("a{i}"), &format!("b{i}")],
            &[&format!("a{j}"), &format!("b{j}")],
        )?;
    }
    b.build()
}

/// A ring of n ≥ 2 stages, each a free choice: from c_i the token goes through x_i
/// (x_in_i, x_out_i) or y_i (y_in_i, y_out_i) to c_{i+1}. 3n reachable markings, 2ⁿ
/// minimal T-semiflows (one branch per stage) and a T-invariant basis of n + 1 vectors.
pub fn choice_ring(n: usize) -> Result<Net> {
    let mut b = NetBuilder::new(format!("choice_ring_{n}"));
    b.describe(format!(
        "{n} two-way choices in a ring: 2^{n} minimal T-semiflows"
    ));
    for i in 0..n {
        b.place(&format!("c{i}"), u32::from(i == 0))?;
        b.place(&format!("x{i}"), 0)?;
        b.place(&format!("y{i}"), 0)?;
    }
    for i in 0..n {
        let j = (i + 1) % n;
        let (c, next) = (format!("c{i}"), format!("c{j}"));
        for branch in ["x", "y"] {
            let mid = format!("{branch}{i}");
            let (tin, tout) = (format!("{branch}_in{i}"), format!("{branch}_out{i}"));
            b.transition(&tin, 1.0)?;
            b.transition(&tout, 1.0)?;
            arcs(&mut b, &tin, &[&c], &[&mid])?;
            arcs(&mut b, &tout, &[&mid], &[&next])?;
        }
    }
    b.build()
}
