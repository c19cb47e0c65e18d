#[liestab::system(
    state = [x, y],
    fields = { f: [sinus(x), log(y)], g: [0, 1] },
    frame = [f, g],
)]
struct S;

fn main() {}
