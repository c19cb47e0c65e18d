//! The shortest complete use of liestab: declare a system, build a controller, simulate.
//!
//! `cargo run --release --example unicycle`

use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller};

/// A unicycle with wheel radius `r`: it rolls along its heading and turns on the spot.
#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, 1] },
    frame = [roll, turn, [roll, turn]],
)]
struct Unicycle {
    r: f64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let robot = Unicycle { r: 0.5 };
    println!("{}", robot.describe());

    // Sideways parking: the sideways direction is the bracket [roll, turn].
    let controller = Controller::builder(robot).gamma(1.0).eps(0.1).build()?;
    let x0 = SVector::from([1.0, -1.0, 2.0]);
    let trajectory = controller.simulate(x0, 10.0).run()?;

    println!("frequencies: {:?}", controller.frequencies());
    for (t, x) in trajectory.times.iter().zip(&trajectory.states).step_by(200) {
        println!("t = {t:5.2}  x = {:8.4} {:8.4} {:8.4}  |x| = {:.2e}", x[0], x[1], x[2], x.norm());
    }
    println!(
        "final |x| = {:.2e}, fitted decay rate {:.3} (gamma = 1), {} RK4 steps",
        trajectory.final_error(),
        trajectory.decay_rate().unwrap_or(f64::NAN),
        trajectory.steps
    );
    Ok(())
}
