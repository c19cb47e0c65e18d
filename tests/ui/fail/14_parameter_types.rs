#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, k] },
    frame = [roll, turn, [roll, turn]],
)]
struct Unicycle { r: f32, k: usize }

#[liestab::system(
    state = [x, y],
    fields = { f: [1, 0], g: [0, 1] },
    frame = [f, g],
)]
struct Tuple(f64);

fn main() {}
