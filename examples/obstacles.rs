//! Potentials: a unicycle driven around a disc obstacle by the gradient-flow law
//! `a = -gamma F(x)^{-1} grad P` (Grushkovskaya and Zuyev, Nonlinear Dynamics 111, 2023), beside
//! the paper's law, which drives through it; and a unicycle following a target that runs
//! around a circle. Draws the plane (`obstacles.png`) into `target/liestab-examples/obstacles`.
//!
//! `cargo run --release --example obstacles`

mod common;

use common::pictures::{color, register_font};
use liestab::models::Unicycle;
use liestab::nalgebra::SVector;
use liestab::{Controller, Integrator, Trajectory};
use plotters::prelude::*;

/// The distance to the origin, with a barrier at the disc's edge that vanishes at the target.
#[liestab::potential(
    state = [x, y, theta],
    value = ((x * x + y * y) * (1 + w / ((x - cx) * (x - cx) + (y - cy) * (y - cy) - r * r))
        + theta * theta) / 2,
)]
#[derive(Clone, Copy, Debug)]
struct AroundDisc {
    w: f64,
    cx: f64,
    cy: f64,
    r: f64,
}

/// A target running around a circle of radius `rho` at angular speed `omega`.
#[liestab::potential(
    state = [x, y, theta],
    time = t,
    value = (powi(x - rho * cos(omega * t), 2) + powi(y - rho * sin(omega * t), 2)
        + powi(theta - omega * t - pi / 2, 2)) / 2,
)]
#[derive(Clone, Copy, Debug)]
struct Circle {
    rho: f64,
    omega: f64,
}

const DISC: AroundDisc = AroundDisc { w: 0.2, cx: -1.0, cy: 0.0, r: 0.3 };
const STARTS: [[f64; 3]; 4] =
    [[-2.0, 0.3, 0.0], [-2.0, -0.4, 1.0], [-1.8, 0.6, -1.0], [-2.2, -0.2, 2.0]];

fn closest(run: &Trajectory<3, 2>) -> f64 {
    run.states.iter().map(|s| (s[0] - DISC.cx).hypot(s[1] - DISC.cy)).fold(f64::INFINITY, f64::min)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let template = Controller::builder(Unicycle { r: 1.0 }).eps(0.5).input_limits([0.5, 2.0]);
    let avoiding = template.clone().potential(DISC).build()?;
    let plain = template.build()?;
    let mut around = Vec::new();
    let mut through = Vec::new();
    println!("disc of radius {} at ({}, {}); eps 0.5, |u| <= (0.5, 2)", DISC.r, DISC.cx, DISC.cy);
    for x0 in STARTS {
        let run = |c: &dyn Fn() -> Result<Trajectory<3, 2>, liestab::RunError<3, 2>>| c();
        let a = run(&|| {
            avoiding.simulate(SVector::from(x0), 200.0).integrator(Integrator::rk4()).run()
        })?;
        let p =
            run(&|| plain.simulate(SVector::from(x0), 200.0).integrator(Integrator::rk4()).run())?;
        println!(
            "from {x0:?}: with the barrier closest {:.3}, final error {:.1e}; paper's law closest {:.3}",
            closest(&a),
            a.final_error(),
            closest(&p)
        );
        around.push(a);
        through.push(p);
    }
    let circle = Circle { rho: 1.0, omega: 0.5 };
    let follower =
        Controller::builder(Unicycle { r: 1.0 }).eps(0.1).gamma(5.0).potential(circle).build()?;
    let path = follower
        .simulate(SVector::from([0.0, -0.5, 0.0]), 4.0 * std::f64::consts::PI)
        .record_every(0.01)
        .run()?;
    let dir = std::path::Path::new("target/liestab-examples/obstacles");
    std::fs::create_dir_all(dir)?;
    let file = dir.join("obstacles.png");
    draw(&file, &around, &through, &path, circle.rho)?;
    println!("wrote {}", file.display());
    Ok(())
}

fn draw(
    file: &std::path::Path,
    around: &[Trajectory<3, 2>],
    through: &[Trajectory<3, 2>],
    path: &Trajectory<3, 2>,
    rho: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    register_font();
    let root = BitMapBackend::new(file, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Around a disc: a potential with a barrier (solid), the paper's law (dotted); a moving target on the circle (black)",
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(30)
        .y_label_area_size(40)
        .build_cartesian_2d(-2.5f64..1.3, -1.2f64..1.2)?;
    chart.configure_mesh().disable_mesh().x_desc("x").y_desc("y").draw()?;
    let disc = (0..=100).map(|k| {
        let s = k as f64 / 100.0 * std::f64::consts::TAU;
        (DISC.cx + DISC.r * s.cos(), DISC.cy + DISC.r * s.sin())
    });
    chart.draw_series(std::iter::once(Polygon::new(
        disc.collect::<Vec<_>>(),
        RGBColor(200, 200, 200).filled(),
    )))?;
    for (k, (a, p)) in around.iter().zip(through).enumerate() {
        let c = color(k);
        chart.draw_series(LineSeries::new(
            a.states.iter().map(|s| (s[0], s[1])),
            c.stroke_width(2),
        ))?;
        let dotted = p
            .states
            .iter()
            .step_by(4)
            .map(|s| plotters::element::Circle::new((s[0], s[1]), 1, c.filled()));
        chart.draw_series(dotted)?;
    }
    let ring = (0..=100).map(|k| {
        let s = k as f64 / 100.0 * std::f64::consts::TAU;
        (rho * s.cos(), rho * s.sin())
    });
    chart.draw_series(LineSeries::new(ring, RGBColor(120, 120, 120).stroke_width(1)))?;
    let follow = path.states.iter().map(|s| (s[0], s[1]));
    chart.draw_series(LineSeries::new(follow, BLACK.stroke_width(1)))?;
    root.present()?;
    Ok(())
}
