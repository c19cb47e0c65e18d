// The control law covers brackets of degree 4 of two fields only.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0], f3: [0, 0, 0, 0, 1] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f3]],
)]
struct ThreeFields;

#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0], f3: [0, 0, 0, 0, 1], f4: [0, 0, 0, 1, 0] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f3], f4]],
)]
struct FourFields;

// A bracket of two brackets has degree 4 but is not a column.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0], f3: [0, 0, 0, 0, 1] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[f1, f2], [f1, f3]]],
)]
struct TwoBrackets;

// The paper writes brackets right-normed.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [f1, [f1, [f1, f2]]]],
)]
struct RightNormed;

fn main() {}
