#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [cos(thetta), sin(theta) * radius, 0], turn: [0, 0, 1] },
    frame = [roll, turn, [roll, turn]],
)]
struct Unicycle { r: f64 }

fn main() {}
