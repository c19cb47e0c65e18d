// The two systems of the DSL's specification, exactly as written there.
use liestab::nalgebra::SVector;
use liestab::ControlAffine;

/// Kinematic car with front-wheel drive.
#[liestab::system(
    state = [x, y, theta, phi],
    fields = {
        drive: [cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi), 0],
        steer: [0, 0, 0, 1],
    },
    frame = [drive, steer, [drive, steer], [[drive, steer], drive]],
)]
pub struct FrontWheelCar;

/// A unicycle whose wheel radius is a parameter.
#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, 1] },
    frame = [roll, turn, [roll, turn]],
)]
pub struct Unicycle { pub r: f64 }

fn main() {
    let f = FrontWheelCar.frame(&SVector::<f64, 4>::new(0.1, 0.2, 0.3, 0.4));
    assert!((f.determinant() + 1.0).abs() < 1e-12);
    let u = Unicycle { r: 2.0 };
    let f32_frame = u.frame(&SVector::<f32, 3>::new(0.0, 0.0, 0.0));
    assert_eq!(f32_frame[(1, 2)], -2.0f32);
    let _: liestab::nalgebra::SMatrix<f64, 3, 2> = u.fields(&SVector::zeros());
}
