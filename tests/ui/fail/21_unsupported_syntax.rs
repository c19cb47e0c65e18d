#[liestab::system(
    state = [x, y],
    fields = { f: [if x > 0.0 { 1 } else { 2 }, x % 2], g: [0, "one"] },
    frame = [f, g],
)]
struct S;

fn main() {}
