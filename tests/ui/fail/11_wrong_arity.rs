#[liestab::system(
    state = [x, y],
    fields = { f: [atan2(x), sin(x, y)], g: [0, 1] },
    frame = [f, g],
)]
struct S;

fn main() {}
