// Brackets of degree 4 that are zero, or equal to another column.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0], f3: [0, 0, 0, 0, 1] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f1], f2], f3]],
)]
struct SelfBracket;

#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f2]],
)]
struct ZeroBracket;

#[liestab::system(
    state = [x1, x2, x3],
    fields = { f1: [1, 0, 0], f2: [0, 1, x1 * x1 * x1 * x2] },
    frame = [f1, [[[f1, f2], f1], f2], [[[f1, f2], f2], f1]],
)]
struct JacobiEqual;

fn main() {}
