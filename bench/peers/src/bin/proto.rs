use liestab::models::UnderwaterVehicle;
use liestab::nalgebra::SVector;
use liestab::ControlAffine;
use std::f64::consts::PI;
use std::time::Instant;

#[inline]
fn harmonic((s, c): (f64, f64), k: u32) -> (f64, f64) {
    let (mut rs, mut rc) = (0.0, 1.0);
    let (mut bs, mut bc) = (s, c);
    let mut k = k;
    while k > 0 {
        if k & 1 == 1 {
            (rs, rc) = (rs * bc + rc * bs, rc * bc - rs * bs);
        }
        (bs, bc) = (2.0 * bs * bc, bc * bc - bs * bs);
        k >>= 1;
    }
    (rs, rc)
}

#[inline(always)]
fn rhs(t: f64, x: &SVector<f64, 6>) -> Result<SVector<f64, 6>, ()> {
    let eps = 0.1;
    let amp = [0.0, 0.0, 0.0, 0.0, PI * 1.0 / eps, PI * 2.0 / eps];
    let kappa = [0u32, 0, 0, 0, 1, 2];
    let b = -x;
    let r = UnderwaterVehicle
        .fused_rhs(x, &b, |a: &SVector<f64, 6>, hi: f64, lo: f64| {
            let cond = hi / lo;
            if !(cond <= 1e10) {
                return Err(());
            }
            let a = a * 10.0;
            let periods = t / eps;
            let base = (2.0 * PI * (periods - periods.floor())).sin_cos();
            let mut u = SVector::<f64, 4>::zeros();
            for (j, col) in UnderwaterVehicle::FRAME.iter().enumerate() {
                let aj = a[j];
                match *col {
                    liestab::FrameColumn::Field(i) => u[i] += aj,
                    liestab::FrameColumn::Bracket(j1, j2) => {
                        let c = 2.0 * (amp[j] * aj.abs()).sqrt();
                        let (s, co) = harmonic(base, kappa[j]);
                        u[j1] += c * aj.signum() * co;
                        u[j2] += c * s;
                    }
                    _ => {}
                }
            }
            Ok(u)
        })
        .unwrap()?;
    Ok(r + SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0]))
}

#[inline(never)]
fn run(x0: SVector<f64, 6>) -> Result<SVector<f64, 6>, ()> {
    let steps = 3200;
    let h = 10.0 / steps as f64;
    let mut x = x0;
    for k in 0..steps {
        let t = k as f64 * h;
        let k1 = rhs(t, &x)?;
        let k2 = rhs(t + 0.5 * h, &(x + k1 * (0.5 * h)))?;
        let k3 = rhs(t + 0.5 * h, &(x + k2 * (0.5 * h)))?;
        let k4 = rhs(t + h, &(x + k3 * h))?;
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    Ok(x)
}

fn main() {
    let x0 = SVector::<f64, 6>::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI]);
    let mut times = vec![];
    let mut last = None;
    for _ in 0..51 {
        let s = Instant::now();
        last = Some(run(std::hint::black_box(x0)));
        times.push(s.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    println!("{:.3} ms {:?}", times[25] * 1e3, last);
}
