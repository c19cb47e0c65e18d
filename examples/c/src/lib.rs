//! Controllers of `liestab::models` as a C library: the front-wheel car in `double` (prefix
//! `car`) and in `float` (prefix `carf`), and the underwater vehicle (prefix `auv`, whose
//! frame is singular at `|x5| = pi/2`, for the error codes). `build.rs` writes the headers
//! to `include/`; `car.c`, `car.cpp`, `car.py` and `carf.c` drive the car with them
//! (`firmware/` builds the `carf` export `no_std` for `carf.c` on a Cortex-M4).

liestab::export_c!(liestab::models::FrontWheelCar, prefix = "car");
liestab::export_c!(liestab::models::FrontWheelCar, prefix = "carf", float = f32);
liestab::export_c!(liestab::models::UnderwaterVehicle, prefix = "auv");
