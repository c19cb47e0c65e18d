"""The front-wheel car's sampled closed loop from Python, through the exported cdylib
(ctypes, no other package): the same settings, start, RK4 and output as car.c.

    python3 car.py LIBRARY [periods [steps_per_period]]

LIBRARY is libliestab_car.so (target/release or target/debug after `cargo build -p
liestab-c-example`). Prints the final state (%.17g)."""

import ctypes
import sys


def dimension(lib, name_fn):
    """How many names the library has for states (or inputs): up to the first NULL."""
    count = 0
    while name_fn(count) is not None:
        count += 1
    return count


def load(path):
    lib = ctypes.CDLL(path)
    for fn in ("car_state_name", "car_input_name", "car_status_message"):
        getattr(lib, fn).restype = ctypes.c_char_p
    lib.car_state_name.argtypes = [ctypes.c_size_t]
    lib.car_input_name.argtypes = [ctypes.c_size_t]
    lib.car_status_message.argtypes = [ctypes.c_int32]
    return lib


def settings_type(n, m):
    """car_settings (car.h), field for field."""

    class Settings(ctypes.Structure):
        _fields_ = [
            ("gamma", ctypes.c_double),
            ("column_gains", ctypes.c_double * n),
            ("eps", ctypes.c_double),
            ("target", ctypes.c_double * n),
            ("frequencies", (ctypes.c_uint32 * 2) * n),
            ("unchecked_frequencies", ctypes.c_uint32),
            ("max_condition", ctypes.c_double),
            ("input_limits", ctypes.c_double * m),
            ("amplitude_weights", ctypes.c_double * m),
        ]

    return Settings


class Car:
    """One controller (car_create / car_free) and the car's closed loop."""

    def __init__(self, lib):
        self.lib = lib
        self.n = dimension(lib, lib.car_state_name)
        self.m = dimension(lib, lib.car_input_name)
        settings_t = settings_type(self.n, self.m)
        lib.car_default_settings.restype = settings_t
        settings = lib.car_default_settings()
        settings.gamma, settings.eps = 1.0, 0.5
        settings.frequencies[2][0] = 7  # [drive, steer]: kappa
        settings.frequencies[3][0], settings.frequencies[3][1] = 1, 4  # [[drive, steer], drive]
        self.eps = settings.eps
        self.handle = ctypes.c_void_p()
        self.check(lib.car_create(ctypes.byref(settings), ctypes.byref(self.handle)), "create")
        self.u = (ctypes.c_double * self.m)()
        self.f = (ctypes.c_double * (self.m * self.n))()
        self.x = (ctypes.c_double * self.n)()
        for fn in ("car_sample", "car_inputs"):
            getattr(lib, fn).argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_void_p]
        lib.car_fields.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
        lib.car_last_error.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t]
        lib.car_free.argtypes = [ctypes.c_void_p]

    def check(self, status, what):
        if status != 0:
            message = ctypes.create_string_buffer(512)
            if self.handle:
                self.lib.car_last_error(self.handle, message, len(message))
            sentence = self.lib.car_status_message(status).decode()
            raise RuntimeError(f"{what}: status {status}: {sentence}: {message.value.decode()}")

    def sample(self, t, x):
        self.x[:] = x
        self.check(self.lib.car_sample(self.handle, t, self.x), "sample")

    def velocity(self, t, x):
        """xdot = f(x) u(t), summed in car.c's order."""
        self.check(self.lib.car_inputs(self.handle, t, self.u), "inputs")
        self.x[:] = x
        self.check(self.lib.car_fields(self.handle, self.x, self.f), "fields")
        n, m, f, u = self.n, self.m, self.f, self.u
        out = []
        for k in range(n):
            acc = f[k] * u[0]
            for i in range(1, m):
                acc += f[i * n + k] * u[i]
            out.append(acc)
        return out

    def rk4_step(self, t, x, h):
        """One classical RK4 step, in liestab::integrate::rk4_step's order of operations."""
        k1 = self.velocity(t, x)
        k2 = self.velocity(t + 0.5 * h, [a + b * (0.5 * h) for a, b in zip(x, k1)])
        k3 = self.velocity(t + 0.5 * h, [a + b * (0.5 * h) for a, b in zip(x, k2)])
        k4 = self.velocity(t + h, [a + b * h for a, b in zip(x, k3)])
        return [
            a + (b + c * 2.0 + d * 2.0 + e) * (h / 6.0)
            for a, b, c, d, e in zip(x, k1, k2, k3, k4)
        ]

    def close(self):
        self.lib.car_free(self.handle)
        self.handle = ctypes.c_void_p()


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    lib = load(sys.argv[1])
    periods = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    steps = int(sys.argv[3]) if len(sys.argv) > 3 else 50
    car = Car(lib)
    x = [0.3, -0.2, 0.2, -0.1]
    h = car.eps / steps
    for j in range(periods):
        tj = float(j) * car.eps
        car.sample(tj, x)
        for k in range(steps):
            x = car.rk4_step(tj + float(k) * h, x, h)
    names = [lib.car_state_name(k).decode() for k in range(car.n)]
    print(" ".join(f"{name} = {value:.17g}" for name, value in zip(names, x)))
    car.close()


if __name__ == "__main__":
    main()
