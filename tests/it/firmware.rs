//! The firmware's closed loops (`examples/embedded`): the same code on the host in `f32` and
//! `f64`, against liestab's own simulation, and (ignored by default; `.ci/run` runs it) on a
//! Cortex-M4 in QEMU, whose printed result must match the host's.

use std::path::{Path, PathBuf};
use std::process::Command;

use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, Feedback, Integrator};
use liestab_embedded::{
    car_controller, car_controller_with_eps, car_inputs, car_sample, closed_loop, run_car,
    run_vehicle, steps_per_period, vehicle_controller, vehicle_controller_with_eps, vehicle_inputs,
    vehicle_sample, Car, CAR_START, EPS, PERIODS, VEHICLE_START,
};

/// `|a - b| / |b|`.
fn relative<const N: usize>(a: &SVector<f64, N>, b: &SVector<f64, N>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn the_downstream_car_is_the_papers_car() {
    let car = Car { l: 1.0 };
    assert_eq!(Car::COLUMN_NAMES, FrontWheelCar::COLUMN_NAMES, "frame = auto picks the paper's");
    for x in [[0.0, 0.0, 0.0, 0.0], [1.0, -0.8, 0.5, 0.3], [-2.0, 0.4, 2.5, -1.1]] {
        let x = SVector::from(x);
        assert!((car.frame(&x) - FrontWheelCar.frame(&x)).norm() < 1e-15);
        assert!((car.fields(&x) - FrontWheelCar.fields(&x)).norm() < 1e-15);
    }
}

/// The firmware's hand-written task loop in `f64` is liestab's sampled simulation with RK4 at
/// the same step, and converges.
#[test]
fn the_task_loop_is_the_sampled_simulation() {
    let car = car_controller::<f64>().unwrap();
    let steps = steps_per_period(&car);
    let t_end = PERIODS as f64 * EPS;
    let sim = Controller::builder(FrontWheelCar).gamma(1.0).eps(EPS).build().unwrap();
    let tr = sim
        .simulate(SVector::from(CAR_START), t_end)
        .feedback(Feedback::Sampled)
        .integrator(Integrator::Rk4 { steps_per_period: Some(steps as usize) })
        .run()
        .unwrap();
    let x = run_car(&car).unwrap();
    let (t, end) = tr.last().unwrap();
    assert!((t - t_end).abs() < 1e-9, "the simulation ended at {t}");
    assert!((x - end).norm() < 1e-12, "{x} vs {end}");
    // gamma = 1 over 10 s: |x| shrinks by about e^-10 (the averaged map's rate).
    let start = SVector::from(CAR_START).norm();
    assert!(x.norm() < 1e-3 * start && x.norm() > 1e-7 * start, "|x(10)| = {}", x.norm());
    // The README's figures at 32 steps per period and kappa: half the step agrees.
    let x0 = SVector::from(CAR_START);
    let finer = closed_loop(&car, x0, PERIODS, 2 * steps, car_sample, car_inputs).unwrap();
    println!("car: half the RK4 step changes x(10) by {:.1e}", (finer - x).norm());
    assert!((finer - x).norm() < 1e-3 * x.norm(), "{finer} vs {x}");

    let vehicle = vehicle_controller::<f64>().unwrap();
    let steps = steps_per_period(&vehicle);
    let sim = Controller::builder(UnderwaterVehicle)
        .gamma(1.0)
        .eps(EPS)
        .degree2_frequencies([1, 2])
        .build()
        .unwrap();
    let tr = sim
        .simulate(SVector::from(VEHICLE_START), t_end)
        .feedback(Feedback::Sampled)
        .integrator(Integrator::Rk4 { steps_per_period: Some(steps as usize) })
        .run()
        .unwrap();
    let x = run_vehicle(&vehicle).unwrap();
    let (t, end) = tr.last().unwrap();
    assert!((t - t_end).abs() < 1e-9, "the simulation ended at {t}");
    assert!((x - end).norm() < 1e-12, "{x} vs {end}");
    let x0 = SVector::from(VEHICLE_START);
    let finer =
        closed_loop(&vehicle, x0, PERIODS, 2 * steps, vehicle_sample, vehicle_inputs).unwrap();
    println!("vehicle: half the RK4 step changes x(10) by {:.1e}", (finer - x).norm());
    assert!((finer - x).norm() < 1e-3 * x.norm(), "{finer} vs {x}");
}

/// The controllers in `f64` with the period `eps` rounded to `f32` as the `f32` controllers
/// have it (0.1 is 0.100000001490116 in `f32`: over 10 s the phases of the two periods drift
/// apart by 1.5e-6 periods, 2e-4 of the inputs, which is not an error of the arithmetic).
fn vehicle_f64_with_f32_period() -> Controller<UnderwaterVehicle, 6, 4> {
    vehicle_controller_with_eps(EPS as f32 as f64).unwrap()
}

fn car_f64_with_f32_period() -> Controller<Car, 4, 2> {
    car_controller_with_eps(EPS as f32 as f64).unwrap()
}

/// Uniform numbers in `[lo, hi)` from the generator's state `seed`.
fn uniform(seed: u64) -> impl FnMut(f64, f64) -> f64 {
    let mut s = liestab_symbolic::rng::Sampler::with_state(seed);
    move |lo, hi| s.uniform(lo, hi)
}

/// `f32` end to end follows `f64`: the inputs at random states and times (the vehicle's by the
/// frame's condition `1 / cos x5`, and the car's), and the closed loops' final states.
#[test]
fn f32_follows_f64() {
    let c32 = vehicle_controller::<f32>().unwrap();
    let c64 = vehicle_f64_with_f32_period();
    let mut uniform = uniform(0x2545_f491_4f6c_dd1d);
    // Worst relative difference of u for 1 / cos x5 in [1, 2), [2, 10), [10, 100), [100, 1000).
    let mut worst = [0.0f64; 4];
    for _ in 0..4000 {
        let x = SVector::<f64, 6>::from_fn(|i, _| {
            if i == 4 {
                uniform(-1.57, 1.57)
            } else {
                uniform(-3.0, 3.0)
            }
        });
        let t = uniform(0.0, 10.0);
        // The same (rounded) state and time for both.
        let (x32, t32) = (x.cast::<f32>(), t as f32);
        let condition = 1.0 / (x32[4] as f64).cos();
        let bucket = match condition {
            c if c < 2.0 => 0,
            c if c < 10.0 => 1,
            c if c < 100.0 => 2,
            c if c < 1000.0 => 3,
            _ => continue,
        };
        let u32 = c32.inputs(t32, &x32).unwrap().cast::<f64>();
        let u64 = c64.inputs(t32 as f64, &x32.cast::<f64>()).unwrap();
        worst[bucket] = worst[bucket].max(relative(&u32, &u64));
    }
    println!(
        "vehicle: worst relative difference of u by condition [1,2) [2,10) [10,100) [100,1000): {}",
        worst.map(|w| format!("{w:.1e}")).join(" ")
    );
    // Measured: 2.7e-6, 1.3e-6, 1.2e-6, 1.8e-6 (3.9e-6 ... with libm's sinf). No loss with the condition: the vehicle's
    // ill-conditioning is a scaling by sec x5 that the pivoted solve undoes exactly.
    assert!(worst.iter().all(|w| *w < 2e-5), "{worst:?}");

    // The car (a second-order bracket, a cube root), by the condition estimate of its frame
    // (the ratio of LU pivots; it grows as cos(phi) -> 0) in [1, 10), [10, 100), [100, 1e3).
    let (car32, car64) = (car_controller::<f32>().unwrap(), car_f64_with_f32_period());
    let mut worst_car = [0.0f64; 3];
    for _ in 0..20000 {
        let x = SVector::<f64, 4>::from_fn(|_, _| uniform(-4.0, 4.0));
        let (x32, t32) = (x.cast::<f32>(), uniform(0.0, 10.0) as f32);
        let bucket = match car64.condition_estimates(&x32.cast::<f64>()).0 {
            c if c < 10.0 => 0,
            c if c < 100.0 => 1,
            c if c < 1000.0 => 2,
            _ => continue,
        };
        let u32 = car32.inputs(t32, &x32).unwrap().cast::<f64>();
        let u64 = car64.inputs(t32 as f64, &x32.cast::<f64>()).unwrap();
        worst_car[bucket] = worst_car[bucket].max(relative(&u32, &u64));
    }
    println!(
        "car: worst relative difference of u by condition [1,10) [10,100) [100,1000): {}",
        worst_car.map(|w| format!("{w:.1e}")).join(" ")
    );
    // Measured: 2.0e-5 (5.3e-5 with libm's sinf; no state reached condition 10). The car's oscillators are faster and
    // larger than the vehicle's (kappa up to 5): the f32 angle's resolution, about 1e-7 rad
    // times kappa, times the oscillation's amplitude over |u|; not the solve.
    assert!(worst_car[0] < 1e-4, "{worst_car:?}");

    // The closed loops, against f64 with the same (f32-rounded) period, relative to the final
    // state (the loops shrink |x| by 1e-4 to 1e-5).
    let x32 = run_car(&car32).unwrap().cast::<f64>();
    let x64 = run_car(&car64).unwrap();
    println!("car loop: f32 - f64 {:.1e} of |x(10)|", relative(&x32, &x64));
    assert!(relative(&x32, &x64) < 1e-2, "car: {x32} vs {x64}");
    let x32 = run_vehicle(&c32).unwrap().cast::<f64>();
    let x64 = run_vehicle(&c64).unwrap();
    println!("vehicle loop: f32 - f64 {:.1e} of |x(10)|", relative(&x32, &x64));
    assert!(relative(&x32, &x64) < 1e-3, "vehicle: {x32} vs {x64}");
}

/// Long runs in `f32`: the time since the period began keeps the phase exact; an absolute
/// `f32` time does not (the limit that `Sample`'s documentation states).
#[test]
fn long_runs_in_f32_pass_the_time_within_the_period() {
    let c32 = vehicle_controller::<f32>().unwrap();
    let c64 = vehicle_f64_with_f32_period();
    let x = SVector::<f64, 6>::from([1.0, -2.0, 0.5, 0.7, 0.4, -1.3]);
    let (x32, x64) = (x.cast::<f32>(), x.cast::<f32>().cast::<f64>());
    let eps = EPS as f32 as f64;
    for (periods, absolute_at_least) in [(10_000u32, 1e-3), (360_000, 1e-2)] {
        let mut worst_local: f64 = 0.0;
        let mut worst_absolute: f64 = 0.0;
        for k in 0..50 {
            let tau = eps * k as f64 / 50.0;
            // f64 at the exact time j eps + tau: its own reduction is exact at this range.
            let u64 = c64.inputs(periods as f64 * eps + tau, &x64).unwrap();
            let local = c32.sample(0.0, &x32).unwrap().inputs(tau as f32).cast::<f64>();
            let absolute = c32.inputs((periods as f64 * eps + tau) as f32, &x32).unwrap();
            worst_local = worst_local.max(relative(&local, &u64));
            worst_absolute = worst_absolute.max(relative(&absolute.cast::<f64>(), &u64));
        }
        println!(
            "after {periods} periods: local time {worst_local:.1e}, absolute f32 time \
             {worst_absolute:.1e}"
        );
        assert!(worst_local < 2e-5, "{worst_local:e}");
        assert!(worst_absolute > absolute_at_least, "{worst_absolute:e}");
    }
}

/// The numbers after `prefix` on the line that starts with it.
fn numbers(output: &str, prefix: &str) -> Vec<f64> {
    let line = output.lines().find(|l| l.starts_with(prefix)).unwrap_or_else(|| {
        panic!("the firmware printed no line `{prefix}`:\n{output}");
    });
    line[prefix.len()..].split_whitespace().filter_map(|w| w.parse().ok()).collect()
}

/// Where the firmware is built: `embedded` in the workspace's target directory (which
/// follows `CARGO_TARGET_DIR`), never in the source tree's `examples/embedded/target`.
fn firmware_target_dir() -> PathBuf {
    // CARGO_TARGET_TMPDIR is `<target dir>/tmp`.
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    tmp.parent().unwrap_or(tmp).join("embedded")
}

#[test]
#[ignore = "needs `rustup target add thumbv7em-none-eabihf` and qemu-system-arm; .ci/run runs it"]
fn firmware_in_qemu_matches_the_host() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/embedded");
    let target = firmware_target_dir();
    let existed = dir.join("target").exists();
    let out = Command::new(env!("CARGO"))
        .args(["run", "--release", "--quiet", "--target-dir"])
        .arg(&target)
        .current_dir(&dir)
        .env_remove("CARGO_TARGET_DIR")
        .env_remove("CARGO_BUILD_TARGET_DIR")
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .output()
        .expect("cargo runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "the firmware failed:\n{stdout}\n{stderr}");
    println!("{stdout}");

    // The printed f32 values (shortest round-trip decimals) as the f32 they are, exactly.
    let printed = |prefix| numbers(&stdout, prefix).iter().map(|&v| v as f32 as f64).collect();
    let car = SVector::<f64, 4>::from_vec(printed("car x(10) ="));
    let vehicle = SVector::<f64, 6>::from_vec(printed("vehicle x(10) ="));
    let car32 = run_car(&car_controller::<f32>().unwrap()).unwrap().cast::<f64>();
    let car64 = run_car(&car_controller::<f64>().unwrap()).unwrap();
    let v32 = run_vehicle(&vehicle_controller::<f32>().unwrap()).unwrap().cast::<f64>();
    let v64 = run_vehicle(&vehicle_controller::<f64>().unwrap()).unwrap();
    println!(
        "car: firmware - host f32 {:.2e}, firmware - host f64 {:.2e}, host f32 - f64 {:.2e}",
        (car - car32).norm(),
        (car - car64).norm(),
        (car32 - car64).norm()
    );
    println!(
        "vehicle: firmware - host f32 {:.2e}, firmware - host f64 {:.2e}, host f32 - f64 {:.2e}",
        (vehicle - v32).norm(),
        (vehicle - v64).norm(),
        (v32 - v64).norm()
    );
    // The law in f32 takes liestab's own f32 kernels on both (the same IEEE arithmetic; the
    // square root is correctly rounded on both): the firmware's run is the host's f32 run
    // (measured: equal bit for bit), and as close to f64 (relative to the final state, which
    // the loops shrink by 1e-4 to 1e-5; the f64 runs here use eps = 0.1 exactly).
    assert!(relative(&car, &car32) < 1e-6, "car: {car} vs {car32}");
    assert!(relative(&vehicle, &v32) < 1e-6, "vehicle: {vehicle} vs {v32}");
    assert!((car - car64).norm() < 2.0 * (car32 - car64).norm() + 1e-9, "car: {car} vs {car64}");
    assert!((vehicle - v64).norm() < 2.0 * (v32 - v64).norm() + 1e-9, "{vehicle} vs {v64}");

    let stack = numbers(&stdout, "stack (closed loops):")[0];
    assert!(stack > 0.0 && stack < 4096.0, "the closed loops used {stack} bytes of stack");

    // The control law's code: what the sampling and actuator steps reach.
    let elf = std::fs::read(target.join("thumbv7em-none-eabihf/release/liestab-embedded"))
        .expect("the firmware's ELF");
    // Nothing is built in the source tree.
    let source_target = dir.join("target");
    assert!(existed || !source_target.exists(), "{} was created", source_target.display());
    for (name, roots) in [
        ("car", ["liestab_embedded::car_sample", "liestab_embedded::car_inputs"]),
        ("vehicle", ["liestab_embedded::vehicle_sample", "liestab_embedded::vehicle_inputs"]),
    ] {
        let functions = code_size(&elf, &roots);
        let total: u64 = functions.iter().map(|f| f.1).sum();
        let part = |pred: &dyn Fn(&str) -> bool| -> u64 {
            functions.iter().filter(|f| pred(&f.0)).map(|f| f.1).sum()
        };
        let liestab = part(&|n| n.starts_with("liestab"));
        let libm = part(&|n| n.starts_with("libm") || n.contains("ComplexField"));
        let soft = part(&|n| n.starts_with("__aeabi") || n.starts_with("compiler_builtins"));
        println!(
            "{name}: control law {total} bytes of .text in {} functions: liestab {liestab} \
             (sample, inputs, solve, the f32 kernels), libm {libm}, compiler builtins {soft} (f64 to f32 and back for parameters and errors; \
             memclr), the rest {} (panics)",
            functions.len(),
            total - liestab - libm - soft
        );
        let others: Vec<String> = functions
            .iter()
            .filter(|f| !f.0.starts_with("liestab"))
            .map(|f| format!("{} {}", f.0.rsplit_once("::h").map_or(&*f.0, |n| n.0), f.1))
            .collect();
        println!("  not liestab's: {}", others.join(", "));
        // Measured with the firmware's opt-level "s": car 6462, vehicle 6664 (12788 and 13064
        // with libm's sincosf and cbrtf, which compute in soft f64).
        // Issue 33's exact input limits (the law's own amplitudes checked, the bracket for
        // extreme gains, LimitsUnreachable) and overflow-free shaping added about 2.5 KiB
        // (car 6462 -> 10122, vehicle 6664 -> 9780 bytes).
        assert!(liestab > 1024 && total < 12 * 1024, "{name}: {functions:?}");
        // The law in f32 computes in f32: no software f64 arithmetic (conversions only).
        let f64_arithmetic = ["__aeabi_dadd", "__aeabi_dsub", "__aeabi_dmul", "__aeabi_ddiv"];
        let f64_kernels = ["libm::math::sincosf", "libm::math::cbrtf", "libm::math::k_"];
        assert!(
            !functions.iter().any(|f| f64_arithmetic.contains(&&*f.0)
                || f64_kernels.iter().any(|k| f.0.starts_with(k))),
            "{name}: {functions:?}"
        );
    }
}

/// The firmware's ELF, built by [`firmware_in_qemu_matches_the_host`] (or by `cargo build
/// --release` in `examples/embedded` with the same target directory).
fn firmware_elf() -> PathBuf {
    firmware_target_dir().join("thumbv7em-none-eabihf/release/liestab-embedded")
}

/// Builds the firmware (release, in [`firmware_target_dir`]).
fn build_firmware() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/embedded");
    let status = Command::new(env!("CARGO"))
        .args(["build", "--release", "--quiet", "--target-dir"])
        .arg(firmware_target_dir())
        .current_dir(&dir)
        .env_remove("CARGO_TARGET_DIR")
        .env_remove("CARGO_BUILD_TARGET_DIR")
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .status()
        .expect("cargo runs");
    assert!(status.success(), "the firmware does not build");
}

/// The instructions that the Cortex-M4 executes per call of the control law's steps, counted
/// in QEMU (`-icount shift=0`) by single-stepping through its GDB stub from a function's
/// entry to its return: every instruction of the call and of everything it calls, exact and
/// deterministic. Prints the counts of the first calls (`sample` once per period,
/// `Sample::inputs` at each RK4 stage); the README's and BENCHMARKS.md's figures.
#[test]
#[ignore = "needs `rustup target add thumbv7em-none-eabihf` and qemu-system-arm; .ci/run runs it"]
fn firmware_instructions_per_update() {
    build_firmware();
    let elf = std::fs::read(firmware_elf()).expect("the firmware's ELF");
    // A short path (a Unix socket's is limited to about 100 bytes), one per test process.
    let socket = std::env::temp_dir().join(format!("liestab-gdb-{}.sock", std::process::id()));
    let _ = std::fs::remove_file(&socket);
    let qemu = Command::new("qemu-system-arm")
        .args(["-machine", "mps2-an386", "-cpu", "cortex-m4", "-nographic"])
        .args(["-semihosting-config", "enable=on,target=native", "-icount", "shift=0", "-S"])
        .arg("-chardev")
        .arg(format!("socket,id=gdb0,path={},server=on,wait=off", socket.display()))
        .args(["-gdb", "chardev:gdb0", "-kernel"])
        .arg(firmware_elf())
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("qemu-system-arm runs");
    // Ends QEMU however the test ends (a failed step or read panics).
    let qemu = KillOnDrop(qemu);
    let mut gdb = Gdb::connect(&socket);
    let mut rows = Vec::new();
    for name in [
        "liestab_embedded::car_sample",
        "liestab_embedded::car_inputs",
        "liestab_embedded::vehicle_sample",
        "liestab_embedded::vehicle_inputs",
    ] {
        let at = symbol(&elf, name);
        let counts: Vec<u64> = (0..3).map(|_| gdb.instructions_of_call(at)).collect();
        rows.push((name, counts));
    }
    drop(gdb);
    drop(qemu);
    let _ = std::fs::remove_file(&socket);
    for (name, counts) in &rows {
        println!("{name}: {counts:?} instructions in its first calls");
        assert!(counts.iter().all(|&c| c > 20 && c < 100_000), "{name}: {counts:?}");
    }
}

/// A child process, killed and reaped when dropped.
struct KillOnDrop(std::process::Child);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// The address of the function whose demangled name starts with `prefix` (one instance).
fn symbol(elf: &[u8], prefix: &str) -> u64 {
    use object::{Object, ObjectSymbol, SymbolKind};
    let file = object::File::parse(elf).expect("an ELF file");
    let found: Vec<u64> = file
        .symbols()
        .filter(|s| s.kind() == SymbolKind::Text && s.size() > 0)
        .filter(|s| {
            s.name().is_ok_and(|n| format!("{:#}", rustc_demangle::demangle(n)).starts_with(prefix))
        })
        .map(|s| s.address() & !1)
        .collect();
    assert_eq!(found.len(), 1, "{prefix}: {found:x?}");
    found[0]
}

/// A minimal client of QEMU's GDB stub (the remote serial protocol): breakpoints, continue,
/// single steps, registers.
struct Gdb {
    stream: std::os::unix::net::UnixStream,
}

impl Gdb {
    fn connect(socket: &Path) -> Gdb {
        for _ in 0..200 {
            if let Ok(stream) = std::os::unix::net::UnixStream::connect(socket) {
                stream.set_read_timeout(Some(std::time::Duration::from_secs(120))).unwrap();
                return Gdb { stream };
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        panic!("QEMU's GDB stub did not open {}", socket.display());
    }

    /// Sends one packet and returns the reply's payload.
    fn command(&mut self, payload: &str) -> String {
        use std::io::{Read, Write};
        let sum = payload.bytes().fold(0u8, |s, b| s.wrapping_add(b));
        write!(self.stream, "${payload}#{sum:02x}").unwrap();
        let mut reply = Vec::new();
        let mut byte = [0u8];
        // Skip the acknowledgement, then read `$payload#xx`.
        loop {
            self.stream.read_exact(&mut byte).unwrap();
            if byte[0] == b'$' {
                break;
            }
        }
        loop {
            self.stream.read_exact(&mut byte).unwrap();
            if byte[0] == b'#' {
                break;
            }
            reply.push(byte[0]);
        }
        let mut sum = [0u8; 2];
        self.stream.read_exact(&mut sum).unwrap();
        self.stream.write_all(b"+").unwrap();
        String::from_utf8(reply).unwrap()
    }

    /// The registers r0 to r15 (13 = sp, 14 = lr, 15 = pc).
    fn registers(&mut self) -> [u64; 16] {
        // `g`: r0 to r15 first, 8 hex digits each, little-endian.
        let hex = self.command("g");
        std::array::from_fn(|r| {
            let word = &hex[8 * r..8 * r + 8];
            u32::from_str_radix(word, 16).unwrap().swap_bytes() as u64
        })
    }

    /// Runs to the next call of the function at `at` and counts the instructions executed
    /// until it returns (to its caller's return address with the stack pointer of its entry).
    fn instructions_of_call(&mut self, at: u64) -> u64 {
        assert_eq!(self.command(&format!("Z0,{at:x},2")), "OK");
        let stop = self.command("c");
        assert!(stop.starts_with('T') || stop.starts_with('S'), "{stop}");
        assert_eq!(self.command(&format!("z0,{at:x},2")), "OK");
        let entry = self.registers();
        assert_eq!(entry[15], at);
        let (ret, sp) = (entry[14] & !1, entry[13]);
        let mut count = 0;
        loop {
            self.command("s");
            count += 1;
            let r = self.registers();
            if r[15] == ret && r[13] == sp {
                return count;
            }
        }
    }
}

/// The functions reachable from those named `roots` (demangled path prefixes) by direct calls
/// and tail calls (Thumb-2 `BL` and `B.W`): name and size in bytes.
fn code_size(elf: &[u8], roots: &[&str]) -> Vec<(String, u64)> {
    use object::{Object, ObjectSection, ObjectSymbol, SymbolKind};
    let file = object::File::parse(elf).expect("an ELF file");
    let text = file.section_by_name(".text").expect("a .text section");
    let (base, data) = (text.address(), text.data().expect(".text is readable"));
    // Functions by start address (the Thumb bit cleared).
    let mut functions: Vec<(u64, u64, String)> = file
        .symbols()
        .filter(|s| s.kind() == SymbolKind::Text && s.size() > 0)
        .filter_map(|s| {
            let name = s.name().ok()?;
            Some((s.address() & !1, s.size(), format!("{:#}", rustc_demangle::demangle(name))))
        })
        .collect();
    functions.sort();
    functions.dedup_by_key(|f| f.0);
    let find = |addr: u64| functions.iter().position(|f| f.0 <= addr && addr < f.0 + f.1);
    let mut todo: Vec<usize> = functions
        .iter()
        .enumerate()
        .filter(|(_, f)| roots.iter().any(|r| f.2.starts_with(r)))
        .map(|(i, _)| i)
        .collect();
    let mut seen = vec![false; functions.len()];
    while let Some(i) = todo.pop() {
        if std::mem::replace(&mut seen[i], true) {
            continue;
        }
        let (start, size, _) = functions[i];
        let code = &data[(start - base) as usize..(start - base + size) as usize];
        let half = |k: usize| u16::from_le_bytes([code[k], code[k + 1]]) as u32;
        let mut k = 0;
        while k + 4 <= code.len() {
            let (h1, h2) = (half(k), half(k + 2));
            if h1 & 0xF800 == 0xF000 && matches!(h2 & 0xD000, 0xD000 | 0x9000) {
                let s = (h1 >> 10) & 1;
                let (j1, j2) = ((h2 >> 13) & 1, (h2 >> 11) & 1);
                let (i1, i2) = (1 ^ (j1 ^ s), 1 ^ (j2 ^ s));
                let imm = (s << 24)
                    | (i1 << 23)
                    | (i2 << 22)
                    | ((h1 & 0x3FF) << 12)
                    | ((h2 & 0x7FF) << 1);
                let offset = ((imm << 7) as i32) >> 7;
                let target = (start + k as u64 + 4).wrapping_add(offset as i64 as u64);
                if let Some(j) = find(target) {
                    todo.push(j);
                }
                k += 4;
            } else {
                // 32-bit Thumb-2 instructions start with 0b11101, 0b11110 or 0b11111.
                k += if h1 >> 11 >= 0b11101 { 4 } else { 2 };
            }
        }
    }
    (0..functions.len())
        .filter(|&i| seen[i])
        .map(|i| (functions[i].2.clone(), functions[i].1))
        .collect()
}

/// The default bound on the frame's condition is `1e10` in `f64` and `1e-3 / f32::EPSILON`
/// (8.4e3) in `f32`: near the vehicle's singular pitch `f32` refuses what `f64` still solves.
#[test]
fn f32_has_a_tighter_default_condition_bound() {
    let x = SVector::<f64, 6>::from([0.0, 0.0, 0.0, 0.3, (2e-5f64).acos(), 0.0]);
    let c64 = vehicle_controller::<f64>().unwrap();
    let c32 = vehicle_controller::<f32>().unwrap();
    assert!(c64.inputs(0.0, &x).is_ok());
    match c32.inputs(0.0, &x.cast::<f32>()) {
        Err(liestab::ControlError::SingularFrame { condition, max_condition, .. }) => {
            let expected = 1e-3 / f32::EPSILON as f64;
            assert!((max_condition / expected - 1.0).abs() < 1e-6, "{max_condition}");
            assert!(condition > max_condition && condition < 1e10, "{condition}");
        }
        other => panic!("expected a singular frame in f32, got {other:?}"),
    }
    // Not refused where the frame is well conditioned.
    assert!(c32.inputs(0.0, &SVector::from([0.0, 0.0, 0.0, 0.3, 1.0, 0.0])).is_ok());
}
