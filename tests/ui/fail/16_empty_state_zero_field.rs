#[liestab::system(state = [], fields = { f: [] }, frame = [])]
struct Empty;

#[liestab::system(
    state = [x, y],
    fields = { f: [0, 0 * x], g: [0, 1] },
    frame = [f, g],
)]
struct ZeroField;

fn main() {}
