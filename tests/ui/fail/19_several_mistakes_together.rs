// Independent mistakes are all reported, and nothing else: the struct still exists, so
// `main` raises no follow-on error.
#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [cos(thetta), sin(theta), 0, 1], turn: [0, 0, 1] },
    frame = [roll, trun, [roll, turn]],
)]
struct Unicycle;

fn main() {
    let _u = Unicycle;
}
