#[liestab::potential(state = [x, y, theta], value = x * x + yy + ln(theta, 2))]
struct UnknownNames;

#[liestab::potential(state = [x, y], value = [x * x, y * y])]
struct NotAScalar;

#[liestab::potential(state = [x, y], vale = x * x)]
struct MisspeltKey;

#[liestab::potential(state = [x, t], time = t, value = x * t)]
struct TimeNamedAsState { w: f64 }

fn main() {}
