#[liestab::system(
    state = [x, y, theta, phi],
    fields = {
        drive: [cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi), 0],
        steer: [0, 0, 0, 1],
    },
    frame = [drive, steer, [drive, steer], [[drive, steer], steer]],
)]
struct Car;

fn main() {}
