// The front-wheel car driven as a ROS 2 node would drive it, without ROS: a timer callback
// reads the state (here from a simulated car integrated with RK4), samples the controller at
// each t_j = j eps, and publishes the inputs as a twist (drive speed, steering rate) at the
// actuator rate until the next sample. Prints the final state (%.17g).
//
//   car_cpp [periods [steps_per_period]]
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "car.h"

namespace {

constexpr int N = CAR_STATES;
constexpr int M = CAR_INPUTS;
using State = std::array<double, N>;

// geometry_msgs/Twist, as far as the car needs it.
struct Twist {
    double linear_x = 0.0;   // drive
    double angular_z = 0.0;  // steer
};

// Throws with the controller's full message when a call is refused.
void check(car_controller *c, car_status s, const char *what) {
    if (s == CAR_STATUS_OK) return;
    char message[512];
    car_last_error(c, message, sizeof message);
    throw std::runtime_error(std::string(what) + ": " + car_status_message(s) + ": " + message);
}

// The controller node: owns the handle (create / free), samples, publishes.
class CarController {
  public:
    explicit CarController(const car_settings &settings) : eps_(settings.eps) {
        car_controller *raw = nullptr;
        car_status s = car_create(&settings, &raw);
        if (s != CAR_STATUS_OK) {
            char message[512];
            car_check_settings(&settings, message, sizeof message);
            throw std::runtime_error(std::string("create: ") + message);
        }
        handle_.reset(raw);
    }

    double eps() const { return eps_; }
    car_controller *handle() const { return handle_.get(); }

    // The sampling timer (period eps): measure the state, hold the coefficients.
    void on_sample(double t, const State &x) { check(handle(), car_sample(handle(), t, x.data()), "sample"); }

    // The actuator timer: the inputs at t, published as a twist.
    Twist on_actuate(double t) const {
        std::array<double, M> u{};
        check(handle(), car_inputs(handle(), t, u.data()), "inputs");
        return Twist{u[CAR_INPUT_DRIVE], u[CAR_INPUT_STEER]};
    }

  private:
    struct Free {
        void operator()(car_controller *c) const { car_free(c); }
    };
    std::unique_ptr<car_controller, Free> handle_;
    double eps_;
};

// The simulated car: xdot = f(x) u with the fields from the library.
State velocity(const CarController &node, double t, const State &x) {
    Twist cmd = node.on_actuate(t);
    const double u[M] = {cmd.linear_x, cmd.angular_z};
    std::array<double, M * N> f{};
    check(node.handle(), car_fields(node.handle(), x.data(), f.data()), "fields");
    State dx{};
    for (int k = 0; k < N; k++) {
        double acc = f[k] * u[0];
        for (int i = 1; i < M; i++) acc += f[i * N + k] * u[i];
        dx[k] = acc;
    }
    return dx;
}

// One classical RK4 step, in liestab::integrate::rk4_step's order of operations.
State rk4_step(const CarController &node, double t, const State &x, double h) {
    auto shifted = [&](const State &k, double by) {
        State y{};
        for (int i = 0; i < N; i++) y[i] = x[i] + k[i] * by;
        return y;
    };
    State k1 = velocity(node, t, x);
    State k2 = velocity(node, t + 0.5 * h, shifted(k1, 0.5 * h));
    State k3 = velocity(node, t + 0.5 * h, shifted(k2, 0.5 * h));
    State k4 = velocity(node, t + h, shifted(k3, h));
    State out{};
    for (int i = 0; i < N; i++) out[i] = x[i] + (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (h / 6.0);
    return out;
}

}  // namespace

int main(int argc, char **argv) {
    int periods = argc > 1 ? std::atoi(argv[1]) : 40;
    int steps = argc > 2 ? std::atoi(argv[2]) : 50;
    car_settings settings = car_default_settings();
    settings.gamma = 1.0;
    settings.eps = 0.5;
    settings.frequencies[CAR_COLUMN_DRIVE_STEER][0] = 7;
    settings.frequencies[CAR_COLUMN_DRIVE_STEER_DRIVE][0] = 1;
    settings.frequencies[CAR_COLUMN_DRIVE_STEER_DRIVE][1] = 4;
    try {
        CarController node(settings);
        State x = {0.3, -0.2, 0.2, -0.1};
        double h = node.eps() / steps;
        for (int j = 0; j < periods; j++) {
            double tj = static_cast<double>(j) * node.eps();
            node.on_sample(tj, x);
            for (int k = 0; k < steps; k++) x = rk4_step(node, tj + static_cast<double>(k) * h, x, h);
        }
        for (int k = 0; k < N; k++) std::printf("%s%s = %.17g", k ? " " : "", car_state_name(k), x[k]);
        std::printf("\n");
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
