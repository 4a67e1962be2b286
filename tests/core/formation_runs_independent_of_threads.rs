//! A formation's vehicles hear each other every step, so a world with a
//! formation flies on one thread: `run_parallel` with any thread count and
//! chunk size gives the numbers of the step loop, bit for bit.

use crate::common;

use std::sync::atomic::AtomicBool;

use circumnav::sim::World;

#[test]
fn any_thread_count_gives_the_step_loops_numbers() {
    let s = common::preset("formation-6-lossy");
    let mut stepped = World::new(&s);
    stepped.run_to_end();
    let want: Vec<_> = (0..3).map(|l| stepped.formation_metrics(l)).collect();
    assert!(want.iter().all(Option::is_some));
    for (threads, chunk) in [(1, 1000), (2, 77), (4, 1 << 15)] {
        let mut w = World::new(&s);
        let never = AtomicBool::new(false);
        w.run_parallel_chunked(threads, chunk, &never, &mut |_, _| {});
        let got: Vec<_> = (0..3).map(|l| w.formation_metrics(l)).collect();
        assert!(got == want, "{threads} threads, chunks of {chunk}");
        for (a, b) in w.flights().iter().zip(stepped.flights()) {
            assert_eq!(a.vehicle, b.vehicle, "{:?}", a.id);
        }
    }
}
