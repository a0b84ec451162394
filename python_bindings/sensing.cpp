// Bindings of the sensing side (docs/sensing.md): the sensor model, the state estimators and
// the SensingConfig a closed-loop run takes. Vector arguments arrive as length-3 float
// arrays (shipbs.sensing broadcasts and validates them, naming the field); the core's
// InvalidParameter becomes a ValueError naming the parameter.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "shipbs/shipbs.hpp"

namespace py = pybind11;
using namespace shipbs;

namespace {

using Arr = Eigen::Vector3d;

py::array_t<double> copy_out(const Eigen::Ref<const Eigen::MatrixXd>& m) {
    py::array_t<double> a({m.rows(), m.cols()});
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j) a.mutable_data()[i * m.cols() + j] = m(i, j);
    if (m.cols() == 1) a = a.reshape({m.rows()});
    return a;
}

SensorChannelParams channel(bool enabled, double rate, const Arr& noise_std, const Arr& bias, int delay,
                            const Arr& dropout) {
    // dropout: [period, start, duration] plus the random rate as a 4th through the caller
    SensorChannelParams c;
    c.enabled = enabled;
    c.rate = rate;
    c.noise_std = noise_std;
    c.bias = bias;
    c.delay = delay;
    c.dropout.period = dropout[0];
    c.dropout.start = dropout[1];
    c.dropout.duration = dropout[2];
    return c;
}

EstimatorKind estimator_kind(const std::string& s) {
    for (EstimatorKind k : {EstimatorKind::ExtendedKalmanFilter, EstimatorKind::PassiveObserver})
        if (s == to_string(k)) return k;
    throw py::value_error("estimator must be 'ekf' or 'passive_observer', got '" + s + "'");
}

Measurement measurement(const std::optional<Arr>& eta, const std::optional<Arr>& nu) {
    Measurement m;
    m.has_pose = eta.has_value();
    m.has_velocity = nu.has_value();
    if (eta) m.eta = *eta;
    if (nu) m.nu = *nu;
    return m;
}

py::dict estimate_dict(const EstimatorOutput& o) {
    py::dict d;
    d["eta_hat"] = copy_out(o.eta_hat);
    d["nu_hat"] = copy_out(o.nu_hat);
    d["d_hat"] = copy_out(o.d_hat);
    d["corrected"] = o.corrected;
    d["status"] = static_cast<int>(o.status);
    return d;
}

}  // namespace

void bind_sensing(py::module_& m) {
    py::class_<SensingConfig>(m, "SensingConfig",
                              "Sensor + state estimator of a closed-loop run (built by shipbs.sensing).")
        .def(py::init([](double dt, double pose_rate, const Arr& pose_noise_std, const Arr& pose_bias, int pose_delay,
                         const Arr& pose_dropout, double pose_dropout_rate, bool velocity_enabled, double velocity_rate,
                         const Arr& velocity_noise_std, const Arr& velocity_bias, int velocity_delay,
                         const Arr& velocity_dropout, double velocity_dropout_rate, bool wrap_heading,
                         std::uint64_t seed, const std::string& estimator, const Arr& q_eta, const Arr& q_nu,
                         const Arr& q_b, const Arr& r_eta, const Arr& r_nu, const Arr& p0_eta, const Arr& p0_nu,
                         const Arr& p0_b, const Arr& bandwidth, const Arr& bias_time_constant,
                         const VesselModel& model) {
                 SensingConfig c;
                 c.enabled = true;
                 c.sensor.pose = channel(true, pose_rate, pose_noise_std, pose_bias, pose_delay, pose_dropout);
                 c.sensor.pose.dropout.rate = pose_dropout_rate;
                 c.sensor.velocity = channel(velocity_enabled, velocity_rate, velocity_noise_std, velocity_bias,
                                             velocity_delay, velocity_dropout);
                 c.sensor.velocity.dropout.rate = velocity_dropout_rate;
                 c.sensor.wrap_heading = wrap_heading;
                 c.sensor.seed = seed;
                 c.estimator.kind = estimator_kind(estimator);
                 c.estimator.ekf = {q_eta, q_nu, q_b, r_eta, r_nu, p0_eta, p0_nu, p0_b};
                 c.estimator.passive = {bandwidth, bias_time_constant};
                 check(c.sensor, dt).throw_if_invalid();
                 make_estimator(c.estimator, model);  // validates the estimator's parameters
                 return c;
             }),
             py::kw_only(), py::arg("dt"), py::arg("pose_rate"), py::arg("pose_noise_std"), py::arg("pose_bias"),
             py::arg("pose_delay"), py::arg("pose_dropout"), py::arg("pose_dropout_rate"), py::arg("velocity_enabled"),
             py::arg("velocity_rate"), py::arg("velocity_noise_std"), py::arg("velocity_bias"),
             py::arg("velocity_delay"), py::arg("velocity_dropout"), py::arg("velocity_dropout_rate"),
             py::arg("wrap_heading"), py::arg("seed"), py::arg("estimator"), py::arg("q_eta"), py::arg("q_nu"),
             py::arg("q_b"), py::arg("r_eta"), py::arg("r_nu"), py::arg("p0_eta"), py::arg("p0_nu"), py::arg("p0_b"),
             py::arg("bandwidth"), py::arg("bias_time_constant"), py::arg("model"),
             "Checked against dt (sensor rates must divide 1/dt) and the estimator's model.")
        .def_property_readonly("estimator",
                               [](const SensingConfig& c) { return std::string(to_string(c.estimator.kind)); })
        .def_property_readonly("pose_period", [](const SensingConfig& c) { return c.sensor.pose.rate; });

    py::class_<Sensor>(m, "Sensor", "Pose (and velocity) sensor: rate, noise, bias, delay, dropouts (seeded).")
        .def(py::init([](const SensingConfig& c, double dt) { return std::make_unique<Sensor>(c.sensor, dt); }),
             py::arg("config"), py::arg("dt"))
        .def("reset", &Sensor::reset, "Forget the history and reseed.")
        .def(
            "sample",
            [](Sensor& s, std::size_t k, const Arr& eta, const Arr& nu) {
                Measurement m;
                const Status st = s.sample(k, VesselState{eta, nu}, m);
                return py::make_tuple(m.has_pose ? py::object(copy_out(m.eta)) : py::object(py::none()),
                                      m.has_velocity ? py::object(copy_out(m.nu)) : py::object(py::none()),
                                      static_cast<int>(st));
            },
            py::arg("k"), py::arg("eta"), py::arg("nu"),
            "Samples at control step k of the true state: (eta or None, nu or None, status).")
        .def_property_readonly("pose_period", &Sensor::pose_period)
        .def_property_readonly("velocity_period", &Sensor::velocity_period);

    py::class_<StateEstimator>(m, "StateEstimator", "EKF or passive observer (see make_estimator).")
        .def_property_readonly("kind", [](const StateEstimator& e) { return std::string(to_string(e.kind())); })
        .def("reset", &StateEstimator::reset, "The next step initializes from its pose.")
        .def(
            "step",
            [](StateEstimator& e, const std::optional<Arr>& eta, const std::optional<Arr>& nu, const Arr& tau,
               double h) {
                EstimatorOutput o;
                e.step(measurement(eta, nu), tau, h, o);
                return estimate_dict(o);
            },
            py::arg("eta"), py::arg("nu"), py::arg("tau"), py::arg("h"),
            "Predict over h with tau held, correct with the samples given (None: no sample).\n"
            "Returns {eta_hat, nu_hat, d_hat, corrected, status}.");

    py::class_<ExtendedKalmanFilter, StateEstimator>(m, "ExtendedKalmanFilter")
        .def_property_readonly("state", [](const ExtendedKalmanFilter& e) { return copy_out(e.state()); })
        .def_property_readonly("covariance", [](const ExtendedKalmanFilter& e) { return copy_out(e.covariance()); });
    py::class_<PassiveObserver, StateEstimator>(m, "PassiveObserver")
        .def_property_readonly("gains", [](const PassiveObserver& o) {
            return py::make_tuple(copy_out(o.gains().k2), copy_out(o.gains().k3), copy_out(o.gains().k4));
        });

    m.def(
        "make_estimator",
        [](const SensingConfig& c, const VesselModel& model) { return make_estimator(c.estimator, model); },
        py::arg("config"), py::arg("model"), "The estimator of a SensingConfig on the given model.");
    m.def(
        "estimator_defaults",
        []() {
            const ExtendedKalmanFilterParams e{};
            const PassiveObserverParams o{};
            py::dict ekf, passive;
            const std::pair<const char*, const Vec3*> fields[] = {
                {"q_eta", &e.q_eta}, {"q_nu", &e.q_nu},     {"q_b", &e.q_b},     {"r_eta", &e.r_eta},
                {"r_nu", &e.r_nu},   {"p0_eta", &e.p0_eta}, {"p0_nu", &e.p0_nu}, {"p0_b", &e.p0_b}};
            for (const auto& [name, v] : fields) ekf[name] = copy_out(*v);
            passive["bandwidth"] = copy_out(o.bandwidth);
            passive["bias_time_constant"] = copy_out(o.bias_time_constant);
            py::dict d;
            d["ekf"] = ekf;
            d["passive_observer"] = passive;
            return d;
        },
        "The C++ defaults of each estimator's parameters: {kind: {name: array}}.");
    m.def(
        "coriolis_damping_jacobian",
        [](const VesselModel& model, const Arr& nu) { return copy_out(coriolis_damping_jacobian(model, nu)); },
        py::arg("model"), py::arg("nu"), "d/dnu of (C(nu) + D(nu)) nu, analytic.");
    m.def(
        "passive_observer_gains",
        [](const VesselModel& model, const Arr& bandwidth) {
            const PassiveObserverGains g = passive_observer_gains(model, bandwidth);
            return py::make_tuple(copy_out(g.k2), copy_out(g.k3), copy_out(g.k4));
        },
        py::arg("model"), py::arg("bandwidth"), "(k2, k3, k4) of the triple-pole tuning rule.");
}
