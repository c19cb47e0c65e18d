// `[f2, f3]` equals `f4`, so this frame of the underwater vehicle is singular everywhere; the
// error names the regular frame that `frame = auto` chooses.
#[liestab::system(
    state = [x1, x2, x3, x4, x5, x6],
    fields = {
        f1: [cos(x5) * cos(x6), cos(x5) * sin(x6), -sin(x5), 0, 0, 0],
        f2: [0, 0, 0, 1, 0, 0],
        f3: [0, 0, 0, sin(x4) * tan(x5), cos(x4), sin(x4) * sec(x5)],
        f4: [0, 0, 0, cos(x4) * tan(x5), -sin(x4), cos(x4) * sec(x5)],
    },
    frame = [f1, f2, f3, f4, [f1, f3], [f2, f3]],
)]
struct Vehicle;

fn main() {}
