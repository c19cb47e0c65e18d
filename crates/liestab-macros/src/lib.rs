//! The `#[liestab::system]` and `#[liestab::potential]` attributes and `export_c!`. Depend on `liestab`, which
//! re-exports them; this crate only hands the tokens to `liestab-symbolic`.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

use proc_macro::TokenStream;

/// Declares a control-affine system `xdot = sum_i f_i(x) u_i` and its frame `F(x)`.
///
/// ```text
/// #[liestab::system(
///     state = [x, y, theta, phi],
///     fields = {
///         drive: [cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi), 0],
///         steer: [0, 0, 0, 1],
///     },
///     frame = [drive, steer, [drive, steer], [[drive, steer], drive]],
/// )]
/// pub struct FrontWheelCar;
/// ```
///
/// # Keys
/// - `state = [x1, ..., xn]`: the state variables, in order (`x[k]` is the `k`-th).
/// - `fields = { name: [e1, ..., en], ... }`: the input fields, one per input, in order; each
///   has exactly `n` entries.
/// - `frame = [...]`: the `n` columns of `F(x)` in order, each a field name (degree 1), a
///   bracket `[a, b]` (degree 2), a bracket `[[a, b], c]` (degree 3) or a bracket
///   `[[[a, b], c], d]` (degree 4) of two fields (`c` and `d` each `a` or `b`: the control
///   law's words `[[[a, b], a], a]`, `[[[a, b], a], b]`, `[[[a, b], b], a]`,
///   `[[[a, b], b], b]`), with `[f, g] = Dg f - Df g`. Brackets are written left-normed: the
///   paper's `[f1, [f1, [f1, f2]]]` is `[[[f1, f2], f1], f1]` (the error for the first says so).
///   (The degree is the number of fields in the bracket; the paper's sets S1, S2 and S3 are the
///   columns of degree 1, 2 and 3; degree 4 is beyond the paper.)
/// - `frame = auto`: the macro chooses `n` columns among the fields and their brackets up to
///   degree 4 (a Hall basis: no `[b, a]` next to `[a, b]`, no `[[b, c], a]` or
///   `[[[a, b], b], a]` that the Jacobi identity expresses by others; in degree 4 only the
///   words of two fields) that are independent at `x = 0` and at sample states near it
///   (coordinates in `[-0.5, 0.5]`, parameters drawn in `[0.5, 2]`): fields first, then
///   brackets of degree 2, then of degree 3, then of degree 4, each time the candidate best
///   conditioned against those already chosen (in degree 4, one extending a chosen bracket of
///   degree 3 first), ties to the earlier one in Hall order (fields as declared, then
///   `[f_i, f_j]`, `i < j`, then `[[f_i, f_j], f_k]`, `k >= i`, then `[[[f_i, f_j], f_k], f_l]`,
///   `i <= k <= l`, lexicographically). The columns are listed in Hall order and are an
///   ordinary frame afterwards; `describe()` and the struct's documentation show the
///   `frame = [...]` line to paste instead. When no such frame exists the error says how many
///   directions the candidates span at `x = 0` (a system that needs a bracket of degree 5, as
///   the chained form of order 6 does, is refused). `frame` is required: omitting it is an
///   error, so that a frame never changes unannounced.
///
/// Named `f64` fields of the struct are parameters and may be used by name in expressions.
///
/// # Expressions
/// Rust syntax over: numeric literals; the state variables; parameters; `pi`; binary
/// `+ - * /`; unary `-`; parentheses; and the functions
///
/// | function | meaning |
/// |---|---|
/// | `sin cos tan sec csc cot` | trigonometric (`tan`, `sec`, `csc`, `cot` become `sin`/`cos`) |
/// | `asin acos atan`, `atan2(y, x)` | inverse trigonometric |
/// | `sinh cosh tanh` | hyperbolic |
/// | `exp ln sqrt` | exponential, natural logarithm, square root |
/// | `abs signum` | absolute value (derivative `signum`), sign (`signum(0) = 1` as in Rust) |
/// | `powi(x, n)` | integer power; `n` an integer literal |
/// | `powf(x, e)`, `pow(x, e)` | real power (an integer constant `e` becomes `powi`) |
///
/// Method syntax is accepted too: `x.sin()`, `x.powi(2)`. `^` is Rust's xor and is rejected.
///
/// # What it generates
/// An implementation of `liestab::ControlAffine<N, M>`: `fields`, `fields_times`, `frame` and
/// `fields_and_frame` (and, when the solve of `F(x) a = b` is specialised, `solve_frame` and
/// the fused closed loop `fused_rhs`), generic over the float type, straight-line and
/// allocation-free, with every common subexpression computed once; and constants naming the state, the fields and the
/// columns, describing the frame (`FRAME`) and giving every entry as a formula
/// (`FRAME_FORMULAS`). Malformed systems are compile errors at the offending tokens.
#[proc_macro_attribute]
pub fn system(attr: TokenStream, item: TokenStream) -> TokenStream {
    liestab_symbolic::expand(attr.into(), item.into()).into()
}

/// Declares a potential (cost) `P(x, t)` on a system's state, differentiated exactly at compile
/// time; [`ControllerBuilder::potential`](../liestab/struct.ControllerBuilder.html) makes the
/// controller descend it.
///
/// ```text
/// #[liestab::potential(
///     state = [x, y, theta],
///     value = (x * x + y * y + theta * theta) / 2 + w / ((x - cx) * (x - cx) + (y - cy) * (y - cy) - r * r),
/// )]
/// pub struct AroundDisc { pub w: f64, pub cx: f64, pub cy: f64, pub r: f64 }
/// ```
///
/// # Keys
/// - `state = [x1, ..., xn]`: the state variables, in the system's order and with its names.
/// - `time = t` (optional): the name of the time, for a potential that moves (a path).
/// - `value = ...`: `P` as one expression, in the syntax of `#[liestab::system]`.
///
/// Named `f64` fields of the struct are parameters.
///
/// # What it generates
/// An implementation of `liestab::Potential<N>`: `value(t, x)` and `gradient(t, x)`, generic
/// over the float type, straight-line and allocation-free, and the formulas as constants.
/// Malformed potentials are compile errors at the offending tokens.
#[proc_macro_attribute]
pub fn potential(attr: TokenStream, item: TokenStream) -> TokenStream {
    liestab_symbolic::expand_potential(attr.into(), item.into()).into()
}

/// Exports one declared system's controller as C functions, in a crate built as a
/// `staticlib` or `cdylib` that depends on `liestab-ffi`:
///
/// ```text
/// liestab::export_c!(liestab::models::FrontWheelCar, prefix = "car");
/// liestab::export_c!(liestab::models::FrontWheelCar, prefix = "carf", float = f32);
/// liestab::export_c!(liestab::models::Unicycle, prefix = "uni", system = Unicycle { r: 0.5 });
/// ```
///
/// # Arguments
/// - the system's type (a `#[liestab::system]` struct);
/// - `prefix = "car"`: every C name starts with it (`car_sample`, `car_settings`,
///   `CAR_STATES`);
/// - `float = f32 | f64` (default `f64`): the type the controller computes in and C passes
///   (`float` or `double`);
/// - `system = expr` (default `Default::default()`): the system value each controller is
///   built with (its parameters).
///
/// # What it generates
/// `#[unsafe(no_mangle)] extern "C"` functions `<prefix>_default_settings`, `_init` (into
/// the caller's storage), `_create` / `_free` (on the heap, with std), `_check_settings`,
/// `_sample`, `_inputs`, `_coefficients`, `_frame`, `_fields`, `_last_error`,
/// `_status_message` and `_state_name` / `_input_name` / `_column_name`, every one returning a
/// status code (`liestab_ffi::Status`) and none letting a panic cross into C; and the
/// aliases `<prefix>_controller`, `<prefix>_settings`, `<prefix>_status`. The header comes
/// from `liestab_ffi::header` (cbindgen) in the crate's build script.
#[proc_macro]
pub fn export_c(input: TokenStream) -> TokenStream {
    liestab_symbolic::c_abi::expand_export_c(input.into()).into()
}
