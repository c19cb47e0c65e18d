#[liestab::system(
    state = [x, y],
    fields = { f: [1e400, x / 0], g: [ln(0) * y, 1 / (2 - 2)] },
    frame = [f, g],
)]
struct S;

fn main() {}
