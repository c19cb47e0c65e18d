#[liestab::system(
    state = [x, y, theta],
    fields = { drive: [cosine(theta), sine(theta), 0], turn: [0, 0, 1] },
    frame = [drive, turn, [drive, turn]],
)]
struct Hovercraft;

fn main() {}
