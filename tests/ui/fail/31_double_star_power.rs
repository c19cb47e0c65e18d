#[liestab::system(
    state = [x, y],
    fields = { f: [1, x ** 2], g: [0, 1] },
    frame = [f, g],
)]
struct S;

fn main() {}
