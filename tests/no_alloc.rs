//! The step loop allocates nothing: a counting global allocator sees the same number of
//! allocations for a run of 10 periods and of 1000 periods (only the preallocated recording
//! buffers), for both integrators and both feedback modes. Allocations are counted on the
//! test's own thread.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use liestab::models::FrontWheelCar;
use liestab::nalgebra::SVector;
use liestab::{Controller, Feedback, Integrator};

struct Counting;

thread_local! {
    // Per thread, so that the test harness's own threads do not count.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_one() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_one();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_one();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn the_step_loop_does_not_allocate() {
    let c = Controller::builder(FrontWheelCar).gamma(1.0).eps(0.05).build().unwrap();
    let x0 = SVector::from([1.0, -0.8, 0.5, 0.3]);
    let drift = |t: f64, _x: &SVector<f64, 4>| SVector::from([0.1 * t.sin(), 0.1, 0.0, 0.0]);
    for feedback in [Feedback::Continuous, Feedback::Sampled] {
        for integrator in [Integrator::rk4(), Integrator::dormand_prince(1e-6, 1e-9)] {
            let count = |t_end: f64| {
                let sim = c
                    .simulate(x0, t_end)
                    .drift(drift)
                    .feedback(feedback)
                    .integrator(integrator)
                    .record_inputs(true)
                    .record_every(0.01);
                let before = allocations();
                let tr = sim.run().expect("runs");
                let after = allocations();
                assert!(tr.steps > (t_end / 0.05) as usize, "{} steps", tr.steps);
                after - before
            };
            let (short, long) = (count(0.5), count(50.0));
            assert_eq!(short, long, "{feedback:?} {integrator:?}: {short} vs {long} allocations");
            // The three recording buffers, the diagnostics and the verdict's error list.
            assert!(long <= 5, "{long} allocations");
        }
    }
}

/// The control law as firmware uses it: building (also when it fails, with the nearest valid
/// choice in the message's data), sampling and the inputs, in `f32` and `f64`.
#[test]
fn building_and_the_control_law_do_not_allocate() {
    use liestab::models::UnderwaterVehicle;
    use liestab::{BuildError, ControlError, FrequencyError};

    let before = allocations();
    let c32 = Controller::builder(UnderwaterVehicle).gamma(1.0).eps(0.1).build_in::<f32>().unwrap();
    let c64 = Controller::builder(UnderwaterVehicle).gamma(1.0).eps(0.1).build().unwrap();
    let x32 = SVector::<f32, 6>::from([1.0, -0.5, 0.3, 0.2, -0.1, 0.4]);
    let s = c32.sample(0.0, &x32).unwrap();
    let u32 = s.inputs(0.03);
    let u64 = c64.inputs(0.03, &x32.cast::<f64>()).unwrap();
    let bad =
        Controller::builder(FrontWheelCar).degree2_frequencies([7]).degree3_frequencies([(3, 1)]);
    let e = bad.build_in::<f32>().unwrap_err();
    let singular = c32.inputs(0.0, &SVector::from([0.0, 0.0, 0.0, 0.0, 1.5707964, 0.0]));
    assert_eq!(allocations(), before, "the control law allocated");

    assert!((u32.cast::<f64>() - u64).norm() < 1e-4 * u64.norm(), "{u32} vs {u64}");
    assert!(matches!(
        e,
        BuildError::Frequency(FrequencyError::NotPositive { name: "kappa4", value: -2, .. })
    ));
    assert!(
        e.to_string().ends_with(
            "nearest valid choice: kappa1 = 3, kappa2 = 5 for column [[drive, steer], drive]"
        ),
        "{e}"
    );
    assert!(matches!(singular, Err(ControlError::SingularFrame { .. })), "{singular:?}");
    // Small enough to return by value (clippy's `result_large_err` limit is 128 bytes).
    assert!(std::mem::size_of::<BuildError>() <= 128, "{}", std::mem::size_of::<BuildError>());
}
