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
