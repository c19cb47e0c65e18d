// `frame = auto` chooses the frame at compile time; it is an ordinary frame afterwards.
use liestab::{ControlAffine, FrameColumn};

#[liestab::system(
    state = [x, y, theta, phi],
    fields = {
        drive: [cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi), 0],
        steer: [0, 0, 0, 1],
    },
    frame = auto,
)]
struct Car;

/// A penny of radius `r`.
#[liestab::system(
    state = [x, y, theta, phi],
    fields = { roll: [r * cos(phi), r * sin(phi), 1, 0], steer: [0, 0, 0, 1] },
    frame = auto,
)]
struct Penny {
    r: f64,
}

fn main() {
    assert_eq!(
        Car::FRAME,
        [
            FrameColumn::field(0),
            FrameColumn::field(1),
            FrameColumn::bracket(0, 1),
            FrameColumn::word([0, 1, 0])
        ]
    );
    assert_eq!(Car::COLUMN_NAMES[3], "[[drive, steer], drive]");
    assert_eq!(Penny::COLUMN_NAMES[3], "[[roll, steer], steer]");
    let penny = Penny { r: 0.5 };
    assert!(penny
        .describe()
        .contains("frame = [roll, steer, [roll, steer], [[roll, steer], steer]]"));
}
