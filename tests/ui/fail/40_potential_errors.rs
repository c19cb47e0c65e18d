#[liestab::potential(state = [x, y, theta], value = x * x + yy + ln(theta, 2))]
struct UnknownNames;

#[liestab::potential(state = [x, y], value = [x * x, y * y])]
struct NotAScalar;

#[liestab::potential(state = [x, y], vale = x * x)]
struct MisspeltKey;

#[liestab::potential(state = [x, t], time = t, value = x * t)]
struct TimeNamedAsState { w: f64 }

#[liestab::potential(state = [x, y])]
struct MissingValue;

#[liestab::potential(state = [x], value = x, value = x)]
struct RepeatedKey;

#[liestab::potential(state = [x, w, x, pi], value = x)]
struct BadStateNames { w: f64 }

#[liestab::potential(state = [x], value = x * t)]
struct TimeWithoutItsKey;

#[liestab::potential(state = [], value = 1)]
struct EmptyState;

fn main() {}
