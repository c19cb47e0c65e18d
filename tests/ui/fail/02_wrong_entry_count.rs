#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [cos(theta), sin(theta)], turn: [0, 0, 1] },
    frame = [roll, turn, [roll, turn]],
)]
struct Unicycle;

fn main() {}
