// The chained form of order 6 needs `[[[[f1, f2], f1], f1], f1]`, a bracket of degree 5.
#[liestab::system(
    state = [x1, x2, x3, x4, x5, x6],
    fields = { f1: [1, 0, x2, x3, x4, x5], f2: [0, 1, 0, 0, 0, 0] },
    frame = auto,
)]
struct Chained6;

fn main() {}
