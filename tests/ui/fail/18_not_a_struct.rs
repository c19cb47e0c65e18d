#[liestab::system(state = [x], fields = { f: [1] }, frame = [f])]
fn not_a_struct() {}

fn main() {}
