//! The emitted solve of `F(x) a = b` (`solve_frame`) against nalgebra's LU, on the models.

use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::ControlAffine;

#[test]
fn quick() {
    let x = SVector::<f64, 6>::from([0.3, -0.2, 0.5, 0.7, -0.4, 1.1]);
    let b = SVector::<f64, 6>::from([1.0, 2.0, -0.5, 0.3, 0.2, -0.7]);
    let (a, hi, lo) = UnderwaterVehicle.solve_frame(&x, &b).unwrap();
    let r = UnderwaterVehicle.frame(&x).lu().solve(&b).unwrap();
    println!("{a} {r} {hi} {lo} {:?}", UnderwaterVehicle::BLOCK_DETERMINANTS);
    assert!((a - r).norm() < 1e-12);
    let _ = FrontWheelCar::FUSED;
}
