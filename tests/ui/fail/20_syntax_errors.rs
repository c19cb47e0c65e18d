#[liestab::system(state = [x, y], fields = { f: [1, 0] g: [0, 1] }, frame = [f, g])]
struct MissingComma;

#[liestab::system(state = [x + 1, y], fields = { f: [1, 0], g: [0, 1] }, frame = [f, g])]
struct StateNotAName;

#[liestab::system(state = [x, y], fields = { f: [1, 0], g: [0, 1] }, frame = [f, g, 3])]
struct ColumnNotAName;

fn main() {}
