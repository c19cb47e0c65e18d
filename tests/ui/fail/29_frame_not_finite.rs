#[liestab::system(
    state = [x, y],
    fields = { f: [sqrt(-1 - x * x), 0], g: [0, 1] },
    frame = [f, g],
)]
struct S;

fn main() {}
