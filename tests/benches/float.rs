//! The control law in `f32` against `f64` on the host: `u(t, x)` (frame, solve, oscillators),
//! `Controller::sample` and `Sample::inputs`, over varying states.
//!
//! `cargo bench -p liestab-tests --bench float`

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, Real};

/// States spread over the vehicle's domain (`|x5| < 1.2`).
fn states<T: Real, const N: usize>(count: usize) -> Vec<SVector<T, N>> {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    (0..count)
        .map(|_| {
            SVector::from_fn(|_, _| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                nalgebra_convert::<T>(1.2 * (2.0 * ((s >> 11) as f64 / (1u64 << 53) as f64) - 1.0))
            })
        })
        .collect()
}

fn nalgebra_convert<T: Real>(v: f64) -> T {
    liestab::nalgebra::convert(v)
}

fn bench_system<S: ControlAffine<N, M> + Copy, const N: usize, const M: usize>(
    c: &mut Criterion,
    name: &str,
    system: S,
) {
    fn run<S: ControlAffine<N, M> + Copy, T: Real, const N: usize, const M: usize>(
        c: &mut Criterion,
        label: String,
        system: S,
    ) {
        let controller = Controller::builder(system).gamma(1.0).eps(0.1).build_in::<T>().unwrap();
        let xs = states::<T, N>(1024);
        let dt: T = nalgebra_convert(0.0137);
        c.bench_function(&format!("{label}/inputs"), |b| {
            let (mut i, mut t) = (0, T::zero());
            b.iter(|| {
                i = (i + 1) & 1023;
                t += dt;
                black_box(controller.inputs(t, black_box(&xs[i])).unwrap())
            })
        });
        c.bench_function(&format!("{label}/sample"), |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) & 1023;
                black_box(
                    controller.sample(T::zero(), black_box(&xs[i])).unwrap().coefficients()[0],
                )
            })
        });
        let held = controller.sample(T::zero(), &xs[0]).unwrap();
        c.bench_function(&format!("{label}/sample_inputs"), |b| {
            let mut t = T::zero();
            b.iter(|| {
                t += dt;
                black_box(held.inputs(black_box(t)))
            })
        });
    }
    run::<S, f64, N, M>(c, format!("{name}/f64"), system);
    run::<S, f32, N, M>(c, format!("{name}/f32"), system);
}

fn float(c: &mut Criterion) {
    bench_system(c, "underwater_vehicle", UnderwaterVehicle);
    bench_system(c, "front_wheel_car", FrontWheelCar);
}

criterion_group!(benches, float);
criterion_main!(benches);
