//! The trailer kit of issue 29: a TurtleBot3 Burger (`|v| <= 0.22 m/s`, `|omega| <= 2.84 rad/s`)
//! pulling two off-hooked trailers with the geometry of the public thesis code
//! (`d0 = 0.115`, `d1 = 0.084`, `l1 = 0.082`, `l2 = 0.089` m), parked by the gradient-flow law
//! within its input limits and without jackknifing (hitch angles below 80 degrees at every
//! recorded instant, measured). The potential weights the hitch angles beyond a 3-degree dead
//! zone, has a logarithmic penalty towards 70 degrees (continued by its Taylor polynomial
//! beyond 66.65 degrees) and a 5 mm dead zone on the position (inside the parking box the law
//! rests).
//!
//! `cargo run --release --example trailer_kit -- --help`

use std::io::Write;

use clap::Parser;
use liestab::models::TwoTrailers;
use liestab::nalgebra::SVector;
use liestab::{
    BuildError, ColumnFrequency, Controller, ControllerBuilder, Integrator, ResonanceRule, Sweep,
    Trajectory, WithPotential,
};

const KIT: TwoTrailers = TwoTrailers { d0: 0.115, d1: 0.084, l1: 0.082, l2: 0.089 };
const LIMITS: [f64; 2] = [0.22, 2.84];
const DEG: f64 = std::f64::consts::PI / 180.0;
const HITCH_BOUND: f64 = 80.0 * DEG;
/// The thesis start and the two others of issue 29 (angles in radians).
pub const STARTS: [[f64; 5]; 3] = [
    [-0.2, -0.2, 45.0 * DEG, 45.0 * DEG, 45.0 * DEG],
    [0.15, -0.1, -0.3, -0.2, -0.1],
    [0.0, 0.2, 0.5, 0.4, 0.6],
];

/// `P = qp (dz(x1)^2 + dz(x2)^2) / 2 + (x3^2 + x4^2 + q5 x5^2) / 2 + wh (g1^2 + g2^2) / 2
/// + wb (B(g1) + B(g2))` with the hitch angles `h1 = x3 - x4`, `h2 = x4 - x5` seen through a
/// dead zone, `g = max(|h| - eh, 0)`, the position's dead zone `dz(u) = max(|u| - d, 0)`, and
/// the penalty `B(g) = -ln(1 - (g / hb)^2)`, continued beyond `g = hc` by its second-order Taylor
/// polynomial (so that a state past the cap is pushed back instead of refused). Written with
/// `max(u, 0) = (u + |u|) / 2` and `min(g, hc) = (g + hc - |g - hc|) / 2`. The dead zones keep
/// the Hessian at the target `diag(qp, qp, 1, 1, q5)`, so that the gain can be large near it.
#[liestab::potential(
    state = [x1, x2, x3, x4, x5],
    value = qp * (powi((abs(x1) - d + abs(abs(x1) - d)) / 2, 2)
            + powi((abs(x2) - d + abs(abs(x2) - d)) / 2, 2)) / 2
        + (x3 * x3 + x4 * x4 + q5 * x5 * x5) / 2
        + wh * (powi((abs(x3 - x4) - eh + abs(abs(x3 - x4) - eh)) / 2, 2)
            + powi((abs(x4 - x5) - eh + abs(abs(x4 - x5) - eh)) / 2, 2)) / 2
        + wb * ((-ln(1 - powi((((abs(x3 - x4) - eh + abs(abs(x3 - x4) - eh)) / 2) + hc - abs(((abs(x3 - x4) - eh + abs(abs(x3 - x4) - eh)) / 2) - hc)) / (2 * hb), 2))
            + 2 * hc / (hb * hb - hc * hc) * (((abs(x3 - x4) - eh + abs(abs(x3 - x4) - eh)) / 2) - hc + abs(((abs(x3 - x4) - eh + abs(abs(x3 - x4) - eh)) / 2) - hc)) / 2
            + (hb * hb + hc * hc) / powi(hb * hb - hc * hc, 2)
                * powi((((abs(x3 - x4) - eh + abs(abs(x3 - x4) - eh)) / 2) - hc + abs(((abs(x3 - x4) - eh + abs(abs(x3 - x4) - eh)) / 2) - hc)) / 2, 2)) + (-ln(1 - powi((((abs(x4 - x5) - eh + abs(abs(x4 - x5) - eh)) / 2) + hc - abs(((abs(x4 - x5) - eh + abs(abs(x4 - x5) - eh)) / 2) - hc)) / (2 * hb), 2))
            + 2 * hc / (hb * hb - hc * hc) * (((abs(x4 - x5) - eh + abs(abs(x4 - x5) - eh)) / 2) - hc + abs(((abs(x4 - x5) - eh + abs(abs(x4 - x5) - eh)) / 2) - hc)) / 2
            + (hb * hb + hc * hc) / powi(hb * hb - hc * hc, 2)
                * powi((((abs(x4 - x5) - eh + abs(abs(x4 - x5) - eh)) / 2) - hc + abs(((abs(x4 - x5) - eh + abs(abs(x4 - x5) - eh)) / 2) - hc)) / 2, 2))),
)]
#[derive(Clone, Copy, Debug)]
pub struct KitPotential {
    /// The position's weight.
    pub qp: f64,
    /// The position's dead zone (m).
    pub d: f64,
    /// The second trailer's heading weight.
    pub q5: f64,
    /// The weight of the hitch angles.
    pub wh: f64,
    /// The hitch angles' dead zone (rad).
    pub eh: f64,
    /// The penalty's weight.
    pub wb: f64,
    /// Where the penalty would be infinite, beyond the dead zone (rad).
    pub hb: f64,
    /// Where the penalty is continued by its Taylor polynomial, beyond the dead zone (rad).
    pub hc: f64,
}

/// The design: the hitch angles flat within 3 degrees, the penalty towards 70 degrees.
pub const DESIGN: KitPotential = KitPotential {
    qp: 1.5,
    d: 0.005,
    q5: 0.7,
    wh: 4.0,
    eh: 3.0 * DEG,
    wb: 1.0,
    hb: 67.0 * DEG,
    hc: 0.95 * 67.0 * DEG,
};

#[derive(Parser)]
#[command(about = "Parks the trailer kit within its limits and its hitch bound")]
struct Cli {
    /// The start: x, y (m), heading, trailer 1 and trailer 2 headings (rad), comma-separated;
    /// by default the three starts of issue 29 one after the other.
    #[arg(long, value_delimiter = ',', num_args = 5, allow_hyphen_values = true)]
    x0: Option<Vec<f64>>,
    /// Simulated seconds.
    #[arg(long, default_value_t = 7200.0)]
    t_end: f64,
    /// Writes `t, x1..x5, u1, u2` (16 rows per shortest oscillation period); with the three
    /// starts, `PATH` gets the start's index before its extension.
    #[arg(long)]
    csv: Option<std::path::PathBuf>,
    /// Dormand-Prince's relative tolerance (absolute: 1e-2 of it).
    #[arg(long, default_value_t = 1e-10)]
    rtol: f64,
    /// Instead: the design helper's view, a sweep over `eps` and `gamma eps` from the three
    /// starts with the hitch bound as the domain, ranked within the limits.
    #[arg(long)]
    sweep: bool,
    /// Overrides the design's period `eps` (s).
    #[arg(long)]
    eps: Option<f64>,
    /// Overrides the design's gain `gamma`.
    #[arg(long)]
    gamma: Option<f64>,
}

/// `gamma eps lambda_max(Hess P) = 1` at the target (`lambda_max = qp = 1.5`).
const GAMMA: f64 = 1.0 / (7.5 * 1.5);

/// The builder of the kit's controller (see [`controller`]).
pub fn builder() -> ControllerBuilder<WithPotential<TwoTrailers, KitPotential>, 5, 2> {
    Controller::builder(KIT)
        .eps(7.5)
        .gamma(GAMMA)
        .degree2_frequencies([17])
        .degree3_frequencies([(9, 10)])
        .degree4_frequencies([ColumnFrequency::Degree4Thrice(4)])
        .resonance_rule(ResonanceRule::Order3)
        .input_limits(LIMITS)
        .amplitude_weights([0.65, 2.84])
        .potential(DESIGN)
}

/// True while both hitch angles are below the bound.
pub fn within_hitch_bound(x: &SVector<f64, 5>) -> bool {
    (x[2] - x[3]).abs() < HITCH_BOUND && (x[3] - x[4]).abs() < HITCH_BOUND
}

/// Ranks `eps` and `gamma eps` around the design: every run must keep the hitch bound (the
/// domain) and the limits; the best cell gets soonest within 2e-2 of the target (`|x|`, in
/// metres and radians) and stays there.
fn sweep(t_end: f64) -> Result<(), Box<dyn std::error::Error>> {
    let domain = within_hitch_bound;
    let table = Sweep::new(builder(), t_end)
        .eps([6.5, 7.5, 8.5])
        .gamma_times_eps([0.33, 0.67, 1.0])
        .initial_states(STARTS.map(SVector::from))
        .domain(&domain)
        .settling_tolerance(2e-2)
        .run()?;
    println!("eps  gamma     worst time to |x| < 2e-2  worst |u| / limit  (ranked, within limits)");
    for cell in table.ranked_cells_by_settling_time(Some(&LIMITS))? {
        let u: Vec<String> = cell
            .worst_peak_inputs
            .iter()
            .zip(LIMITS)
            .map(|(p, l)| format!("{:.2}", p / l))
            .collect();
        let time = cell.worst_settling_time.map_or("-".to_string(), |t| format!("{t:.0} s"));
        println!("{:<4} {:<9.5} {:<26} [{}]", cell.eps, cell.gamma, time, u.join(", "));
    }
    let failed = table.cells().iter().filter(|c| c.fraction_failed > 0.0).count();
    println!("{failed} cells had a run that left the hitch bound or failed");
    Ok(())
}

/// The kit's controller: eps 7.5 s, `gamma eps lambda_max(Hess P) = 1` at the target,
/// frequencies `(17; 9, 10; 4)` (valid under the order-3 rule), weights favouring the turning
/// input.
pub fn controller() -> Result<Controller<WithPotential<TwoTrailers, KitPotential>, 5, 2>, BuildError>
{
    builder().build()
}

/// In the parking box: the robot within 1 cm, every heading within 1 degree.
fn parked(x: &SVector<f64, 5>) -> bool {
    x[0].hypot(x[1]) <= 0.01 && (2..5).all(|k| x[k].abs() <= DEG)
}

/// The first recorded time after which every recorded state is in the box.
pub fn time_to_park(run: &Trajectory<5, 2>) -> Option<f64> {
    let last_out = run.states.iter().rposition(|x| !parked(x));
    match last_out {
        None => run.times.first().copied(),
        Some(k) => run.times.get(k + 1).copied(),
    }
}

/// The largest hitch angle `max(|x3 - x4|, |x4 - x5|)` over the recorded states.
pub fn largest_hitch(run: &Trajectory<5, 2>) -> f64 {
    run.states.iter().map(|x| (x[2] - x[3]).abs().max((x[3] - x[4]).abs())).fold(0.0, f64::max)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let cli = Cli::parse();
    if cli.sweep {
        return sweep(cli.t_end);
    }
    let mut b = builder();
    if let Some(eps) = cli.eps {
        b = b.eps(eps);
    }
    if let Some(gamma) = cli.gamma {
        b = b.gamma(gamma);
    }
    let c = b.build()?;
    let starts: Vec<[f64; 5]> = match &cli.x0 {
        Some(v) => vec![[v[0], v[1], v[2], v[3], v[4]]],
        None => STARTS.to_vec(),
    };
    let shortest = c.eps() / f64::from(c.max_kappa());
    for (i, x0) in starts.iter().enumerate() {
        let run = c
            .simulate(SVector::from(*x0), cli.t_end)
            .record_every(shortest / 16.0)
            .record_inputs(true)
            .integrator(Integrator::dormand_prince(cli.rtol, 1e-2 * cli.rtol))
            .run()?;
        let park = time_to_park(&run).map_or("not parked".to_string(), |t| format!("{t:.1} s"));
        let hitch = largest_hitch(&run);
        let u: Vec<String> =
            (0..2).map(|k| format!("{:.3}", run.peak_inputs[k] / LIMITS[k])).collect();
        println!(
            "from {x0:?}: parked after {park}; largest hitch {:.1} deg (bound {:.0}); largest |u_i| / limit_i [{}]",
            hitch / DEG,
            HITCH_BOUND / DEG,
            u.join(", ")
        );
        if let Some(path) = &cli.csv {
            let path = if starts.len() > 1 {
                path.with_extension(format!("{i}.csv"))
            } else {
                path.clone()
            };
            let mut w = std::io::BufWriter::new(std::fs::File::create(&path)?);
            writeln!(w, "t,x1,x2,x3,x4,x5,u1,u2")?;
            for ((t, x), u) in run.times.iter().zip(&run.states).zip(&run.inputs) {
                writeln!(w, "{t},{},{},{},{},{},{},{}", x[0], x[1], x[2], x[3], x[4], u[0], u[1])?;
            }
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}
