//! The textbook's three service scenes of a robotic cell as members of the cycle set
//! (Khomchenko's course, the cell lecture; in scheduling terms Sethi et al. 1992 and,
//! for two grippers, Sethi, Sidney & Sriskandarajah 2001):
//!
//! * `one_gripper` — serve the machines in reverse process order, starting by unloading
//!   the last one: A_0, A_m, A_{m−1}, …, A_1 (the order that keeps every machine loaded,
//!   the classic "reverse" cycle);
//! * `one_gripper_storage` — the same, but the next blank is fetched from the input to a
//!   storage position next to M_1 while M_1 works (storage station m + 2), so M_1 is
//!   reloaded from beside it;
//! * `two_grippers` — the robot arrives at each machine holding what it needs: take a
//!   blank, at M_1 unload with the free gripper and load the blank (a gripper switch),
//!   at M_2 the same with M_1's part, …, put the finished part into the output.

use crate::operation::{ops_from_order, Op};

/// Name of the reverse-order one-gripper scene.
pub const ONE_GRIPPER: &str = "one_gripper";
/// Name of the one-gripper scene with a storage position next to M_1.
pub const ONE_GRIPPER_STORAGE: &str = "one_gripper_storage";
/// Name of the two-gripper swap scene.
pub const TWO_GRIPPERS: &str = "two_grippers";

/// A_0, A_m, A_{m−1}, …, A_1 as operations (gripper 0).
pub fn one_gripper(m: usize) -> Vec<Op> {
    let order: Vec<usize> = std::iter::once(0).chain((1..=m).rev()).collect();
    ops_from_order(&order)
}

/// The reverse order with the blank staged in storage m + 2, rotated to start at the
/// input: I→S, M_1→M_2, S→M_1, M_m→O, M_{m−1}→M_m, …, M_2→M_3.
pub fn one_gripper_storage(m: usize) -> Vec<Op> {
    let s = m + 2;
    let mut ops = vec![
        Op::unload(0, 0),
        Op::load(s, 0),
        Op::unload(1, 0),
        Op::load(2, 0),
        Op::unload(s, 0),
        Op::load(1, 0),
    ];
    for i in (2..=m).rev() {
        ops.push(Op::unload(i, 0));
        ops.push(Op::load(i + 1, 0));
    }
    ops
}

/// The swap scene: unload I (g0); at each M_i unload with the free gripper, switch,
/// load the carried part; finally load O.
pub fn two_grippers(m: usize) -> Vec<Op> {
    let mut ops = vec![Op::unload(0, 0)];
    let mut carry = 0;
    for i in 1..=m {
        let free = 1 - carry;
        ops.push(Op::unload(i, free));
        ops.push(Op::load(i, carry));
        carry = free;
    }
    ops.push(Op::load(m + 1, carry));
    ops
}

/// The scenes a cell with `grippers` grippers and `storage` positions can run, by name.
pub fn scenes(m: usize, grippers: usize, storage: usize) -> Vec<(&'static str, Vec<Op>)> {
    let mut v = vec![(ONE_GRIPPER, one_gripper(m))];
    if storage >= 1 {
        v.push((ONE_GRIPPER_STORAGE, one_gripper_storage(m)));
    }
    if grippers >= 2 {
        v.push((TWO_GRIPPERS, two_grippers(m)));
    }
    v
}
