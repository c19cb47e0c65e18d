#[liestab::system(
    state = [x, theta],
    fields = { f: [cos(theta) * pi, 0], g: [0, 1] },
    frame = [f, g],
)]
struct S {
    pi: f64,
}

fn main() {}
