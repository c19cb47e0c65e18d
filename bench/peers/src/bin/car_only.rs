use liestab::models::FrontWheelCar;
use liestab::nalgebra::SVector;
use liestab::Controller;
use std::f64::consts::PI;
fn main() {
    let car: Controller<FrontWheelCar, 4, 2> = Controller::builder(FrontWheelCar)
        .column_gains([15.0, 15.0, 15.0 / 7.0, 3.0])
        .eps(0.5)
        .pair_frequencies([7])
        .triple_frequencies([(1, 4)])
        .build()
        .unwrap();
    let x0 = SVector::<f64, 4>::from([5.0, 3.0, -PI / 2.0, PI / 4.0]);
    let mut acc = 0.0;
    for _ in 0..400 {
        let x = car
            .rk4_final_state(
                std::hint::black_box(x0),
                10.0,
                2240,
                |_t, _x: &SVector<f64, 4>| SVector::zeros(),
                |t: f64| SVector::<f64, 2>::new(2.0 * (10.0 * PI * t).cos(), (20.0 * PI * t).sin()),
            )
            .unwrap();
        acc += x[0];
    }
    println!("{acc}");
}
