//! The front-wheel car's controller (`liestab::models::FrontWheelCar`) as a C library, in
//! `double` (prefix `car`) and in `float` (prefix `carf`). `build.rs` writes the headers,
//! `include/car.h` and `include/carf.h`; `car.c`, `car.cpp` and `car.py` drive the car with
//! them.

liestab::export_c!(liestab::models::FrontWheelCar, prefix = "car");
liestab::export_c!(liestab::models::FrontWheelCar, prefix = "carf", float = f32);
