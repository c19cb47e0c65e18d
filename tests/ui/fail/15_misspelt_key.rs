#[liestab::system(
    state = [x, y],
    feilds = { f: [1, 0], g: [0, 1] },
    frame = [f, g],
)]
struct S;

#[liestab::system(state = [x, y], fields = { f: [1, 0], g: [0, 1] })]
struct Missing;

fn main() {}
