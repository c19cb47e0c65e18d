// `frame` is `auto` or a list of columns.
#[liestab::system(state = [x, y], fields = { f: [1, 0], g: [0, 1] }, frame = automatic)]
struct Misspelt;

// With `frame = auto`, mistakes in the fields are reported alone: the frame is chosen only
// from fields that are right.
#[liestab::system(state = [x, y], fields = { f: [1, 0], g: [0, sin(z)] }, frame = auto)]
struct UnknownName;

// A field that is not defined at the origin leaves nothing to choose a frame from.
#[liestab::system(state = [x, y], fields = { f: [1 / x, 0], g: [0, 1] }, frame = auto)]
struct Pole;

fn main() {}
