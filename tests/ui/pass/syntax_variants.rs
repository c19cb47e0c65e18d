// Method syntax, every function, parameters, generics and trailing commas.
use liestab::nalgebra::SVector;
use liestab::ControlAffine;

#[liestab::system(
    state = [a, b, c],
    fields = {
        f: [a.sin().powi(2) + sqrt(1 + b * b), exp(-a) * ln(2 + b * b) + atan2(b, 1 + a * a), k],
        g: [0, tanh(c) + sinh(a) * cosh(b) + atan(c) + asin(0.5) + acos(0.25), 1],
        h: [powf(2 + a * a, 1.5) + pow(3 + c * c, c) + abs(a) + signum(b), sec(a) + cot(1 + c * c) + csc(2 + b * b), tan(c) / pi],
    },
    frame = [f, g, [f, g],],
)]
#[derive(Clone, Debug)]
struct Everything<Tag: Clone> {
    k: f64,
    #[allow(dead_code)]
    tag: Tag,
}

fn main() {
    let s = Everything { k: 1.5, tag: "x" };
    let (fields, frame) = s.fields_and_frame(&SVector::<f64, 3>::new(0.3, 0.2, 0.1));
    assert_eq!(fields[(2, 0)], 1.5);
    assert_eq!(frame.column(0), fields.column(0));
    assert!(frame.iter().all(|v| v.is_finite()));
}
