#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [cos(theta), sin(theta), 0], turn: [0, 0, 1], push: [1, 0, 0] },
    frame = [roll, [turn, turn], [turn, push]],
)]
struct Unicycle;

fn main() {}
