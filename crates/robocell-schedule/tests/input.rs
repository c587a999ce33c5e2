//! Bad input is an error naming the argument and the entry; bad cycles are results.

use robocell_schedule::instance::additive;
use robocell_schedule::operation::{check_ops, check_order, Op};
use robocell_schedule::optimize::{optimal_cycle, Options};
use robocell_schedule::{Instance, InstanceInput, LoadedTravel, ScheduleError};

fn base(m: usize) -> InstanceInput {
    let n = m + 2;
    InstanceInput {
        processing: vec![1.0; m],
        travel_empty: vec![vec![1.0; n]; n],
        travel_loaded: LoadedTravel::Adjacent(vec![1.0; m + 1]),
        pick: vec![0.1; n],
        place: vec![0.1; n],
        grippers: 1,
        ..InstanceInput::default()
    }
}

fn argument(r: Result<Instance, ScheduleError>) -> (String, String) {
    match r {
        Err(ScheduleError::Input { argument, message }) => (argument, message),
        Ok(_) => panic!("accepted bad input"),
    }
}

#[test]
fn errors_name_argument_and_entry() {
    let (a, _) = argument(Instance::new(base(0)));
    assert_eq!(a, "processing");
    let mut x = base(2);
    x.travel_empty[2][0] = -1.0;
    let (a, msg) = argument(Instance::new(x));
    assert_eq!(a, "travel_empty");
    assert!(msg.contains("[2][0]") && msg.contains("negative"), "{msg}");
    let mut x = base(2);
    x.pick[3] = f64::NAN;
    let (a, msg) = argument(Instance::new(x));
    assert_eq!(a, "pick");
    assert!(msg.contains("[3]"), "{msg}");
    let mut x = base(2);
    x.travel_empty.pop();
    assert_eq!(argument(Instance::new(x)).0, "travel_empty");
    let mut x = base(2);
    x.travel_loaded = LoadedTravel::Matrix(vec![vec![1.0; 3]; 4]);
    let (a, msg) = argument(Instance::new(x));
    assert_eq!(a, "travel_loaded");
    assert!(msg.contains("(4, 3)"), "{msg}");
    let mut x = base(2);
    x.no_wait = vec![true];
    assert_eq!(argument(Instance::new(x)).0, "no_wait");
    let mut x = base(2);
    x.grippers = 0;
    assert_eq!(argument(Instance::new(x)).0, "grippers");
    let mut x = base(2);
    x.storage = 1;
    assert_eq!(argument(Instance::new(x)).0, "travel_empty");
}

#[test]
fn orders_and_operations_checked() {
    assert!(check_order(&[0, 1, 2], 2).is_ok());
    assert_eq!(check_order(&[0, 1, 2, 0, 2, 1], 2).unwrap(), 2);
    assert!(check_order(&[0, 1], 2).is_err());
    assert!(check_order(&[0, 1, 1], 2).is_err());
    assert!(check_order(&[0, 1, 3], 2).is_err());
    let c = additive(&[1.0, 2.0], 1.0, 0.1, 0).unwrap();
    assert!(check_ops(&c, &[Op::unload(7, 0)]).is_err());
    assert!(check_ops(&c, &[Op::unload(0, 1)]).is_err());
    assert!(check_ops(&c, &[]).is_err());
}

#[test]
fn options_checked() {
    let c = additive(&[1.0, 2.0], 1.0, 0.1, 0).unwrap();
    for (o, name) in [
        (
            Options {
                units: 3,
                ..Options::default()
            },
            "k",
        ),
        (
            Options {
                top: 0,
                ..Options::default()
            },
            "top",
        ),
    ] {
        match optimal_cycle(&c, &o) {
            Err(ScheduleError::Input { argument, .. }) => assert_eq!(argument, name),
            other => panic!("{other:?}"),
        }
    }
}
