//! Firmware for a Cortex-M4F (QEMU's `mps2-an386`): runs the car's and the underwater
//! vehicle's closed loops in `f32` and prints the final states, the stack used and the size of
//! the code, through semihosting. `cargo run --release` in this directory runs it in QEMU.

#![no_std]
#![no_main]

use core::panic::PanicInfo;

use cortex_m_rt::{entry, exception, ExceptionFrame};
use cortex_m_semihosting::{debug, hprintln};

/// Fills the free RAM between the statics and the stack with this word before the run.
const PAINT: u32 = 0x5EED_C0DE;
/// Left unpainted below the stack pointer (this function's own frame).
const MARGIN: usize = 256;

extern "C" {
    /// The lowest address the stack may grow to (above .bss, .uninit and the heap's start).
    static mut _stack_end: u32;
    static __stext: u32;
    static __etext: u32;
}

/// Paints the free stack; returns the stack pointer at the time.
fn paint_stack() -> usize {
    let sp = cortex_m::register::msp::read() as usize;
    let mut p = (&raw mut _stack_end) as usize;
    while p < sp - MARGIN {
        // SAFETY: between the stack's limit and below the live stack, nothing is in use (no
        // interrupts are enabled).
        unsafe { core::ptr::write_volatile(core::ptr::with_exposed_provenance_mut(p), PAINT) };
        p += 4;
    }
    sp
}

/// The deepest stack use since [`paint_stack`]: bytes below its stack pointer (at least
/// `MARGIN`, which is not painted).
fn stack_used(sp: usize) -> usize {
    let mut p = (&raw mut _stack_end) as usize;
    // SAFETY: reads the painted region only.
    while p < sp
        && unsafe { core::ptr::read_volatile(core::ptr::with_exposed_provenance::<u32>(p)) }
            == PAINT
    {
        p += 4;
    }
    sp - p
}

#[entry]
fn main() -> ! {
    match run() {
        Ok(()) => debug::exit(debug::EXIT_SUCCESS),
        Err(e) => {
            hprintln!("error: {}", e);
            debug::exit(debug::EXIT_FAILURE);
        }
    }
    loop {
        cortex_m::asm::wfi();
    }
}

/// The firmware's two controllers.
type CarController = liestab::Controller<liestab_embedded::Car, 4, 2, f32>;
type VehicleController = liestab::Controller<liestab::models::UnderwaterVehicle, 6, 4, f32>;

/// Builds both controllers and runs both loops, measuring the stack of each phase.
fn run() -> Result<(), &'static str> {
    let sp = paint_stack();
    let (car, vehicle) = build_both()?;
    let build_stack = stack_used(sp);

    let sp = paint_stack();
    let (xc, xv) = run_both(&car, &vehicle)?;
    let loop_stack = stack_used(sp);

    hprintln!("car x(10) = {:e} {:e} {:e} {:e}", xc[0], xc[1], xc[2], xc[3]);
    hprintln!(
        "vehicle x(10) = {:e} {:e} {:e} {:e} {:e} {:e}",
        xv[0],
        xv[1],
        xv[2],
        xv[3],
        xv[4],
        xv[5]
    );
    hprintln!("stack (build): {} bytes", build_stack);
    hprintln!("stack (closed loops): {} bytes", loop_stack);
    let code = (&raw const __etext) as usize - (&raw const __stext) as usize;
    hprintln!(".text (whole firmware): {} bytes", code);
    Ok(())
}

/// Both controllers; out of line, so that the build's whole stack lies below the mark that
/// [`paint_stack`] leaves in `run`.
#[inline(never)]
fn build_both() -> Result<(CarController, VehicleController), &'static str> {
    use liestab_embedded::{car_controller, vehicle_controller};
    let car = car_controller::<f32>().map_err(|_| "the car's controller does not build")?;
    let vehicle =
        vehicle_controller::<f32>().map_err(|_| "the vehicle's controller does not build")?;
    Ok((car, vehicle))
}

/// Both closed loops' final states; out of line, as [`build_both`].
#[inline(never)]
fn run_both(
    car: &CarController,
    vehicle: &VehicleController,
) -> Result<(liestab::nalgebra::SVector<f32, 4>, liestab::nalgebra::SVector<f32, 6>), &'static str>
{
    use liestab_embedded::{run_car, run_vehicle};
    let xc = run_car(car).map_err(|_| "the car's control law failed")?;
    let xv = run_vehicle(vehicle).map_err(|_| "the vehicle's control law failed")?;
    Ok((xc, xv))
}

/// A fault ends the emulation with a failure instead of cortex-m-rt's endless loop, so that
/// CI cannot hang on it.
#[exception]
unsafe fn HardFault(frame: &ExceptionFrame) -> ! {
    hprintln!("hard fault at pc = {:#010x}", frame.pc());
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(info: &PanicInfo) -> ! {
    hprintln!("panic: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
