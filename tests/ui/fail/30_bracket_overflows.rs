#[liestab::system(
    state = [x, y],
    fields = { f: [1, 0], g: [0, 1e308 * x * x * x] },
    frame = [f, [f, g]],
)]
struct S;

fn main() {}
