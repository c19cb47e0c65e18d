#[liestab::system(
    state = [x, y, x, r],
    fields = { f: [1, 0, 0, 0], f: [0, 1, 0, 0] },
    frame = [f, f, f, f],
)]
struct S { r: f64 }

fn main() {}
