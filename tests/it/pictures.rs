//! Every kind of picture the examples write (closed-loop figures with the log-scale error, top
//! views, the animation, heatmaps, the basin plot) is written and not empty, drawn from short
//! runs of the examples' scenarios. What the pictures show is looked at, not asserted.

use liestab_tests::pictures;
use liestab_tests::scenarios;

use std::path::{Path, PathBuf};

use liestab::models::{OneTrailer, RollingPenny, TwoTrailers};
use liestab::nalgebra::SVector;
use liestab::{Controller, Feedback};
use pictures::*;
use scenarios::*;

/// A fresh folder for this test's pictures.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("pictures").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The file exists, starts like its format and is more than a header.
fn written(path: &Path) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let magic: &[u8] =
        if path.extension().is_some_and(|e| e == "gif") { b"GIF89a" } else { b"\x89PNG\r\n\x1a\n" };
    assert!(bytes.starts_with(magic), "{} is not a {:?} file", path.display(), path.extension());
    assert!(bytes.len() > 2000, "{} has only {} bytes", path.display(), bytes.len());
}

#[test]
fn car_figure_top_views_and_animation() {
    let dir = folder("car");
    let runs: Vec<_> = [car_controller_published(15.0, 0.5), car_controller_valid_gains(15.0, 0.5)]
        .into_iter()
        .map(|c| {
            c.unwrap()
                .simulate(car_x0(), 1.0)
                .drift(car_drift)
                .feedback(Feedback::Continuous)
                .run()
                .unwrap()
        })
        .collect();
    let figure = dir.join("fig2.png");
    let shown = [Run::new("published", &runs[0]), Run::new("valid", &runs[1])];
    closed_loop(&figure, "Fig. 2, 1 s", &shown).unwrap();
    written(&figure);
    let car = Car { wheelbase: 1.0 };
    let extent = Extent::of(&car, &[&runs[0], &runs[1]]);
    for (k, tr) in runs.iter().enumerate() {
        let top = dir.join(format!("top_{k}.png"));
        top_view(&top, "Fig. 2 from above", &car, tr, k, extent).unwrap();
        written(&top);
    }
    let gif = dir.join("parking.gif");
    animation(&gif, "Fig. 2", &car, &runs[0], Extent::of(&car, &[&runs[0]]), 3, 100, 1).unwrap();
    written(&gif);
}

#[test]
fn vehicle_penny_and_unicycle_figures_and_top_views() {
    let dir = folder("others");
    let c = underwater_controller(10.0, 0.1).unwrap();
    let vehicle = c
        .simulate(underwater_x0(), 1.0)
        .drift(underwater_drift_1b)
        .domain(underwater_domain)
        .feedback(Feedback::Continuous)
        .run()
        .unwrap();
    let penny = Controller::builder(RollingPenny { r: 0.5 })
        .build()
        .unwrap()
        .simulate(SVector::from([0.5, -0.5, 0.5, 0.5]), 2.0)
        .run()
        .unwrap();
    let c = Controller::builder(unicycle()).gamma(1.0).eps(0.1).build().unwrap();
    let rover = c.simulate(unicycle_x0(), 2.0).run().unwrap();
    let reference = Reference { gamma: 1.0, eps: 0.1 };

    let f = dir.join("fig1b.png");
    closed_loop(&f, "Fig. 1b, 1 s", &[Run::new("", &vehicle)]).unwrap();
    written(&f);
    let f = dir.join("penny.png");
    closed_loop(&f, "penny", &[Run::new("", &penny).with_reference(reference)]).unwrap();
    written(&f);
    let f = dir.join("unicycle.png");
    closed_loop(&f, "unicycle", &[Run::new("", &rover).with_reference(reference)]).unwrap();
    written(&f);

    let sub = Submarine { length: 2.0 };
    let f = dir.join("fig1b_top.png");
    top_view(&f, "Fig. 1b from above", &sub, &vehicle, 0, Extent::of(&sub, &[&vehicle])).unwrap();
    written(&f);
    let disc = Disc { r: 0.5 };
    let f = dir.join("penny_top.png");
    top_view(&f, "penny", &disc, &penny, 0, Extent::of(&disc, &[&penny])).unwrap();
    written(&f);
    let body = Rover { length: 0.3 };
    let f = dir.join("unicycle_top.png");
    top_view(&f, "unicycle", &body, &rover, 0, Extent::of(&body, &[&rover])).unwrap();
    written(&f);
}

#[test]
fn trailer_top_views() {
    let dir = folder("trailers");
    let one = Controller::builder(OneTrailer { d0: 0.1, l1: 1.0 })
        .build()
        .unwrap()
        .simulate(SVector::from([0.2, 0.3, 0.4, 0.2]), 2.0)
        .run()
        .unwrap();
    let two = Controller::builder(TwoTrailers::PAPER)
        .build()
        .unwrap()
        .simulate(SVector::from([0.2, 0.3, 0.4, 0.2, -0.3]), 1.0)
        .run()
        .unwrap();
    let body = Train { length: 0.3, hitches: vec![(0.1, 1.0)] };
    let f = dir.join("one_top.png");
    top_view(&f, "one trailer", &body, &one, 0, Extent::of(&body, &[&one])).unwrap();
    written(&f);
    let body = Train { length: 0.3, hitches: vec![(0.1, 1.0), (0.1, 1.0)] };
    let f = dir.join("two_top.png");
    top_view(&f, "two trailers", &body, &two, 0, Extent::of(&body, &[&two])).unwrap();
    written(&f);
}

#[test]
fn heatmaps_and_basin_plot() {
    let dir = folder("tuning");
    let (es, gs) = ([0.02, 0.1, 0.5], [0.5, 3.0, 20.0]);
    let cells: Vec<(f64, f64, f64)> = es
        .iter()
        .flat_map(|e| gs.iter().map(move |g| (*e, *g, if e * g > 5.0 { f64::NAN } else { e * g })))
        .collect();
    let theorem = |eps: f64| 1.0 / eps;
    for log in [false, true] {
        let f = dir.join(format!("map_{log}.png"));
        let map = Heatmap {
            title: "a map",
            note: "grey: failed",
            x: ("eps", &es),
            y: ("gamma", &gs),
            cells: &cells,
            quantity: "gamma * eps (1)",
            log,
            bright_is_large: log,
            curve: Some(("gamma * eps = 1", &theorem)),
        };
        heatmap(&f, &map).unwrap();
        written(&f);
    }
    let f = dir.join("basin.png");
    let radii = [0.5, 1.0, 2.0, 4.0];
    basin_plot(&f, "basin", &radii, &[("a", vec![1.0, 1.0, 0.5, 0.2]), ("b", vec![1.0; 4])])
        .unwrap();
    written(&f);
}

#[test]
fn axis_numbers_read_as_written() {
    let shorts: Vec<String> = [0.02, 0.0381, 5.47, 20.0, 1234.6, -0.5, 1e-13, 0.1 + 0.2]
        .iter()
        .map(|v| short(*v))
        .collect();
    assert_eq!(shorts, ["0.02", "0.0381", "5.47", "20", "1235", "-0.5", "0", "0.3"]);
    let twos: Vec<String> =
        [0.0042, 0.042, 4.25, 42.0, 999.0, 1500.0].iter().map(|v| two_digits(*v)).collect();
    assert_eq!(twos, ["4.2e-3", "0.042", "4.2", "42", "999", "1.5e3"]);
    let powers: Vec<String> = [-5.0, -2.0, 0.0, 3.0, 4.0].iter().map(|p| power_label(*p)).collect();
    assert_eq!(powers, ["1e-5", "0.01", "1", "1000", "1e4"]);
}
