#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [cos(theta), sin(theta), 0], turn: [0, 0, 1] },
    frame = [roll, turn, [rol, turn]],
)]
struct Unicycle;

fn main() {}
