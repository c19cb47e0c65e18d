//! Writes the C headers of the exports in `src/lib.rs` to `include/` (cbindgen, through
//! `liestab_ffi::header`); a header changes only when the export does.

use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab_ffi::header::Header;

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-changed=src/lib.rs");
    let headers = [
        ("car", Header::new(&FrontWheelCar, "car")),
        ("carf", Header::new(&FrontWheelCar, "carf").f32()),
        ("auv", Header::new(&UnderwaterVehicle, "auv")),
    ];
    for (name, header) in headers {
        let generated = header.generate().unwrap_or_else(|e| panic!("the header {name}.h: {e}"));
        generated.write(format!("include/{name}.h")).unwrap_or_else(|e| panic!("{e}"));
    }
}
