use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller};
use std::f64::consts::PI;
use std::time::Instant;

fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let reps: usize = std::env::args().nth(2).and_then(|a| a.parse().ok()).unwrap_or(51);
    let mut times = vec![];
    if which == "car" {
        let c: Controller<FrontWheelCar, 4, 2> = Controller::builder(FrontWheelCar)
            .column_gains([15.0, 15.0, 15.0 / 7.0, 3.0])
            .eps(0.5)
            .pair_frequencies([7])
            .triple_frequencies([(1, 4)])
            .build()
            .unwrap();
        let x0 = SVector::<f64, 4>::from([5.0, 3.0, -PI / 2.0, PI / 4.0]);
        let mut last = None;
        for _ in 0..reps {
            let s = Instant::now();
            last = Some(c.rk4_final_state(
                std::hint::black_box(x0),
                10.0,
                2240,
                |t: f64, x: &SVector<f64, 4>| {
                    FrontWheelCar.fields(x)
                        * SVector::<f64, 2>::new(2.0 * (10.0 * PI * t).cos(), (20.0 * PI * t).sin())
                },
            ));
            times.push(s.elapsed().as_secs_f64());
        }
        println!("{last:?}");
    } else {
        let c: Controller<UnderwaterVehicle, 6, 4> = Controller::builder(UnderwaterVehicle)
            .gamma(10.0)
            .eps(0.1)
            .pair_frequencies([1, 2])
            .build()
            .unwrap();
        let x0 = SVector::<f64, 6>::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI]);
        let mut last = None;
        for _ in 0..reps {
            let s = Instant::now();
            last = Some(c.rk4_final_state(
                std::hint::black_box(x0),
                10.0,
                3200,
                |t: f64, _x: &SVector<f64, 6>| {
                    SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0])
                },
            ));
            times.push(s.elapsed().as_secs_f64());
        }
        println!("{last:?}");
    }
    times.sort_by(f64::total_cmp);
    println!("{:.3} ms", times[times.len() / 2] * 1e3);
}
