#[liestab::system(
    state = [x, y],
    fields = { f: [1, powi(x, 1.5)], g: [0, powi(y, x)] },
    frame = [f, g],
)]
struct S;

fn main() {}
