//! The exported car driven from C, C++ and Python: each program is compiled with the
//! system's compilers against the library this crate builds, run, and its final state
//! compared with the Rust sampled loop at the same RK4 steps, bit for bit (the programs'
//! RK4 repeats `liestab::integrate::rk4_step`'s operations in the same order, and `-ffp-contract=off`
//! keeps the compilers from fusing them). The refusals' codes and messages are the Rust
//! API's errors, and the header declares exactly what the library exports.

use std::path::PathBuf;
use std::process::Command;

use liestab::integrate::rk4_step;
use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::{self, SVector};
use liestab::{ControlAffine, Controller, Real};
use liestab_ffi::Status;

const PERIODS: usize = 40;
const STEPS: usize = 50;
const X0: [f64; 4] = [0.3, -0.2, 0.2, -0.1];

/// The example's settings, as the programs set them: gamma eps = 0.5, valid frequencies.
fn controller<T: Real>() -> Controller<FrontWheelCar, 4, 2, T> {
    Controller::builder(FrontWheelCar)
        .gamma(1.0)
        .eps(0.5)
        .degree2_frequencies([7])
        .degree3_frequencies([(1, 4)])
        .build_in::<T>()
        .expect("the example's settings are valid")
}

/// The Rust sampled loop: sample at each `t_j` (or at 0, with the time since it, when
/// `relative`), RK4 under `xdot = fields(x) u(t)` with the held coefficients.
fn rust_loop<T: Real>(relative: bool) -> SVector<T, 4> {
    let c = controller::<T>();
    let mut x: SVector<T, 4> = SVector::from(X0.map(|v| nalgebra::convert(v)));
    let h = c.eps() / nalgebra::convert(STEPS as f64);
    for j in 0..PERIODS {
        let tj = if relative { T::zero() } else { nalgebra::convert::<f64, T>(j as f64) * c.eps() };
        let sample = c.sample(tj, &x).expect("a regular frame");
        let mut f = |t: T, y: &SVector<T, 4>| -> Result<_, ()> {
            Ok(c.system().fields(y) * sample.inputs(t))
        };
        for k in 0..STEPS {
            let t = tj + nalgebra::convert::<f64, T>(k as f64) * h;
            x = rk4_step(&mut f, t, &x, h).expect("no error");
        }
    }
    x
}

/// Where cargo put this crate's libraries for this test: beside the test in `deps/` (the
/// library is a dependency of the test as an `rlib`, and cargo builds its three crate types
/// at once).
fn library(file: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test's path");
    let lib = exe.parent().expect("target/<profile>/deps/<test>").join(file);
    assert!(lib.exists(), "{} is missing: cargo builds it with this test", lib.display());
    lib
}

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Compiles `sources` with `compiler` (`$CC` / `$CXX` or the system's) against the static
/// library into the test's temporary folder.
fn compile(compiler: (&str, &str), std: &str, sources: &str, out: &str) -> PathBuf {
    let cc = std::env::var(compiler.0).unwrap_or_else(|_| compiler.1.to_string());
    let exe = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(out);
    let dir = manifest_dir();
    let status = Command::new(&cc)
        .args([std, "-O2", "-ffp-contract=off", "-Wall", "-Wextra", "-Werror", "-pedantic"])
        .arg(format!("-I{}", dir.join("include").display()))
        .arg(dir.join(sources))
        .arg(library("libliestab_car.a"))
        .args(["-lm", "-lpthread", "-ldl", "-o"])
        .arg(&exe)
        .status()
        .unwrap_or_else(|e| panic!("{cc} could not be run ({e}): install gcc and g++"));
    assert!(status.success(), "{cc} failed on {sources}");
    exe
}

/// Runs a program and returns its standard output.
fn run(program: &mut Command) -> String {
    let out = program.output().expect("the program runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{program:?} failed: {stderr}");
    String::from_utf8(out.stdout).expect("UTF-8")
}

/// `x = 1 y = 2 ...` as the values, checking the names.
fn final_state(line: &str) -> Vec<f64> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let names: Vec<&str> = words.chunks(3).map(|w| w[0]).collect();
    assert_eq!(names, FrontWheelCar::STATE_NAMES, "in {line:?}");
    words.chunks(3).map(|w| w[2].parse().expect("a number")).collect()
}

fn assert_bits(program: &str, got: &[f64], want: &SVector<f64, 4>) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(got), bits(want.as_slice()), "{program}: {got:?} != Rust's {want:?}");
    // And the loop parked the car.
    assert!(want.norm() < 1e-10, "{want:?}");
}

#[test]
fn the_c_program_drives_the_car_as_rust_does_bit_for_bit() {
    let exe = compile(("CC", "cc"), "-std=c11", "car.c", "car");
    let out = run(Command::new(exe).args([PERIODS.to_string(), STEPS.to_string()]));
    assert_bits("car.c", &final_state(&out), &rust_loop::<f64>(false));
}

#[test]
fn the_cpp_node_drives_the_car_as_rust_does_bit_for_bit() {
    let exe = compile(("CXX", "c++"), "-std=c++17", "car.cpp", "car_cpp");
    let out = run(Command::new(exe).args([PERIODS.to_string(), STEPS.to_string()]));
    assert_bits("car.cpp", &final_state(&out), &rust_loop::<f64>(false));
}

#[test]
fn the_float_export_drives_the_car_as_rust_f32_does_bit_for_bit() {
    let exe = compile(("CC", "cc"), "-std=c11", "carf.c", "carf");
    let out = run(Command::new(exe).args([PERIODS.to_string(), STEPS.to_string()]));
    let got: Vec<f32> = final_state(&out).iter().map(|v| *v as f32).collect();
    let want = rust_loop::<f32>(true);
    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&got), bits(want.as_slice()), "carf.c: {got:?} != Rust's {want:?}");
    assert!(want.norm() < 1e-6, "{want:?}");
}

#[test]
fn the_python_script_drives_the_car_as_rust_does_bit_for_bit() {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string());
    if Command::new(&python).arg("--version").output().is_err() {
        println!("skipped: {python} not found (set PYTHON to run car.py against the cdylib)");
        return;
    }
    let out = run(Command::new(&python)
        .arg(manifest_dir().join("car.py"))
        .arg(library("libliestab_car.so"))
        .args([PERIODS.to_string(), STEPS.to_string()]));
    assert_bits("car.py", &final_state(&out), &rust_loop::<f64>(false));
}

/// One line of `car errors`: `label: code: sentence | full message`.
struct Refusal {
    code: i32,
    sentence: String,
    message: String,
}

fn refusals() -> std::collections::HashMap<String, Refusal> {
    let exe = compile(("CC", "cc"), "-std=c11", "car.c", "car_errors");
    let out = run(Command::new(exe).arg("errors"));
    out.lines()
        .map(|line| {
            let (label, rest) = line.split_once(": ").expect("label: ...");
            let (code, rest) = rest.split_once(": ").expect("code: ...");
            let (sentence, message) = rest.split_once(" | ").unwrap_or((rest, ""));
            let refusal = Refusal {
                code: code.parse().expect("a code"),
                sentence: sentence.to_string(),
                message: message.trim_end().to_string(),
            };
            (label.to_string(), refusal)
        })
        .collect()
}

/// The refusal is `status`, with its sentence and (if given) the Rust error's message.
fn assert_refusal(got: &Refusal, status: Status, message: Option<String>) {
    assert_eq!(got.code, status as i32, "{status:?}");
    assert_eq!(got.sentence, status.message().to_str().expect("ASCII"));
    if let Some(message) = message {
        assert_eq!(got.message, message);
    }
}

#[test]
fn every_refusal_is_the_rust_error_as_a_status_with_its_message() {
    let r = refusals();
    let valid = || Controller::builder(FrontWheelCar).gamma(1.0).eps(0.5).degree2_frequencies([7]);
    let eps = valid().degree3_frequencies([(1, 4)]).eps(-1.0).build().expect_err("eps < 0");
    assert_refusal(&r["eps"], Status::InvalidParameter, Some(eps.to_string()));
    let resonant = valid().degree3_frequencies([(1, 3)]).build().expect_err("2 kappa1 = kappa4");
    assert_refusal(&r["frequencies"], Status::InvalidFrequency, Some(resonant.to_string()));
    let c = controller::<f64>();
    let nan = c.sample(0.5, &SVector::from([0.0, f64::NAN, 0.0, 0.0])).expect_err("NaN");
    assert_refusal(&r["nan"], Status::NonFiniteState, Some(nan.to_string()));
    let sample = c.sample(0.0, &SVector::from(X0)).expect("regular");
    let late = sample.try_inputs(f64::INFINITY).expect_err("no phase");
    assert_refusal(&r["time"], Status::InvalidTime, Some(late.to_string()));
    assert_refusal(&r["null"], Status::NullPointer, None);
    assert_refusal(&r["misaligned"], Status::MisalignedPointer, None);
    assert_eq!((r["unknown"].code, r["unknown"].sentence.as_str()), (1234, "unknown status code"));

    let half_pi = std::f64::consts::FRAC_PI_2;
    let steep = SVector::from([0.0, 0.0, 0.0, 0.0, half_pi, 0.0]);
    let at_target =
        Controller::builder(UnderwaterVehicle).target(steep).build().expect_err("singular");
    assert_refusal(&r["auv target"], Status::SingularAtTarget, Some(at_target.to_string()));
    let auv = Controller::builder(UnderwaterVehicle).build().expect("regular at 0");
    let singular = auv.sample(0.0, &steep).expect_err("det F = 1 / cos x5");
    assert_refusal(&r["auv singular"], Status::SingularFrame, Some(singular.to_string()));
    let unsampled = Status::NotSampled.message().to_str().expect("ASCII").to_string();
    assert_refusal(&r["auv unsampled"], Status::NotSampled, Some(unsampled));
}

/// The `car_`, `carf_` and `auv_` functions the header declares.
fn declared(header: &str, prefix: &str) -> Vec<String> {
    let text =
        std::fs::read_to_string(manifest_dir().join("include").join(header)).expect("header");
    // Each `prefix...(`: an identifier followed by an opening parenthesis.
    let mut names: Vec<String> = text
        .match_indices(prefix)
        .filter(|(at, _)| !text[..*at].ends_with(|c: char| c.is_alphanumeric() || c == '_'))
        .filter_map(|(at, _)| {
            let rest = &text[at..];
            let end = rest.find(|c: char| !(c.is_alphanumeric() || c == '_'))?;
            rest[end..].starts_with('(').then(|| rest[..end].to_string())
        })
        .collect();
    names.sort();
    names.dedup();
    names
}

#[test]
fn the_headers_declare_exactly_what_the_library_exports() {
    use object::{Object, ObjectSymbol};
    let bytes = std::fs::read(library("libliestab_car.so")).expect("the cdylib");
    let file = object::File::parse(&*bytes).expect("an ELF file");
    let exported: Vec<String> = file
        .dynamic_symbols()
        .filter(|s| s.is_definition())
        .filter_map(|s| s.name().ok().map(str::to_string))
        .collect();
    for (header, prefix) in [("car.h", "car_"), ("carf.h", "carf_"), ("auv.h", "auv_")] {
        let declared = declared(header, prefix);
        let mut ours: Vec<String> =
            exported.iter().filter(|s| s.starts_with(prefix)).cloned().collect();
        ours.sort();
        assert_eq!(declared, ours, "{header}");
        assert_eq!(declared.len(), 17, "{declared:?}");
    }
}

/// Runs `program`, naming the package that provides it when it is missing.
fn run_tool(program: &mut Command, package: &str) -> String {
    match program.output() {
        Ok(out) if out.status.success() => String::from_utf8(out.stdout).expect("UTF-8"),
        Ok(out) => panic!("{program:?} failed: {}", String::from_utf8_lossy(&out.stderr)),
        Err(e) => panic!("{program:?} could not be run ({e}): install {package}"),
    }
}

/// `carf.c` linked with the `no_std` library (`firmware/`) for a Cortex-M4 and run in
/// QEMU's mps2-an386 ends at the host's `f32` bits. Needs the Arm toolchain and QEMU:
/// `cargo test -p liestab-c-example --test c_abi -- --ignored`.
#[test]
#[ignore = "needs gcc-arm-none-eabi, libnewlib-arm-none-eabi and qemu-system-arm"]
fn the_float_program_on_a_cortex_m4_ends_where_rust_f32_does() {
    let dir = manifest_dir();
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    // Beside this build, never in the source tree (as tests/firmware.rs builds the firmware).
    let target = tmp.parent().expect("<target>/tmp").join("c-firmware");
    let cargo = env!("CARGO");
    run_tool(
        Command::new(cargo)
            .current_dir(dir.join("firmware"))
            .args(["build", "--release", "--target-dir"])
            .arg(&target)
            .env_remove("RUSTFLAGS"),
        "the thumbv7em-none-eabihf target (rustup target add thumbv7em-none-eabihf)",
    );
    let lib = target.join("thumbv7em-none-eabihf/release/libliestab_carf.a");
    let elf = tmp.join("carf.elf");
    run_tool(
        Command::new("arm-none-eabi-gcc")
            .args(["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"])
            .args(["-O2", "-ffp-contract=off", "-std=c11", "-Wall", "-Wextra", "-Werror"])
            .args(["-pedantic", "--specs=rdimon.specs", "-Wl,--gc-sections"])
            .arg("-Wl,--no-warn-execstack")
            .arg(format!("-I{}", dir.join("include").display()))
            .arg("-T")
            .arg(dir.join("firmware/link.ld"))
            .arg(dir.join("firmware/startup.c"))
            .arg(dir.join("carf.c"))
            .arg(lib)
            .args(["-lm", "-o"])
            .arg(&elf),
        "gcc-arm-none-eabi and libnewlib-arm-none-eabi",
    );
    let out = run_tool(
        Command::new("timeout")
            .args(["120", "qemu-system-arm", "-machine", "mps2-an386", "-cpu", "cortex-m4"])
            .args(["-nographic", "-semihosting-config", "enable=on,target=native", "-kernel"])
            .arg(&elf),
        "qemu-system-arm",
    );
    let got: Vec<f32> = final_state(&out).iter().map(|v| *v as f32).collect();
    let want = rust_loop::<f32>(true);
    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&got), bits(want.as_slice()), "Cortex-M4: {got:?} != Rust's {want:?}");
}

/// The guide's C fragment (docs/guide/src/c-abi.md) compiles against the generated header and
/// links with the library: its lines after the `#include` become the body of a function of
/// the sampling instant `t_j` and the current time `t`.
#[test]
fn the_guides_c_fragment_compiles_and_links() {
    let guide = manifest_dir().join("../../docs/guide/src/c-abi.md");
    let text = std::fs::read_to_string(&guide).expect("the guide's C chapter");
    let block = text.split("```c\n").nth(1).and_then(|r| r.split("```").next()).expect("a C block");
    let (include, body) = block.split_once('\n').expect("an #include, then code");
    assert_eq!(include, "#include \"car.h\"");
    let program = format!(
        "{include}\nvoid fragment(double t_j, double t);\nvoid fragment(double t_j, double t) {{\n{body}}}\nint main(void) {{ fragment(0.0, 0.1); return 0; }}\n"
    );
    let source = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("guide_fragment.c");
    std::fs::write(&source, program).expect("write the fragment");
    let exe = compile(("CC", "cc"), "-std=c11", source.to_str().expect("UTF-8"), "guide_fragment");
    run(&mut Command::new(exe));
}
