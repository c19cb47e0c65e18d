// Two commuting fields in R^3: every bracket vanishes, so nothing reaches the third direction.
#[liestab::system(
    state = [x, y, z],
    fields = { east: [1, 0, 0], north: [0, 1, 0] },
    frame = auto,
)]
struct Planar;

fn main() {}
