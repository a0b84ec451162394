// Bindings of the sensing side (docs/sensing.md): the sensor model and the state estimators.
// Their parameter structs (SensingConfig, SensorParams, ...) are classes built from their
// field lists (params.cpp); the core's InvalidParameter becomes a ValueError naming the field.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>

#include "shipbs/shipbs.hpp"
#include "structs.hpp"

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

Measurement measurement(const std::optional<Arr>& eta, const std::optional<Arr>& nu) {
    Measurement m;
    m.has_pose = eta.has_value();
    m.has_velocity = nu.has_value();
    if (eta) m.eta = *eta;
    if (nu) m.nu = *nu;
    return m;
}

py::dict estimate_dict(const EstimatorOutput& o) { return shipbs_py::output_dict(o); }

}  // namespace

void bind_sensing(py::module_& m) {
    m.def(
        "check_sensing",
        [](const SensingConfig& c, double dt, const VesselModel& model) {
            check(c.sensor, dt).throw_if_invalid();
            make_estimator(c.estimator, model);  // validates the estimator's parameters
        },
        py::arg("config"), py::arg("dt"), py::arg("model"),
        "ValueError naming the field if the sensor does not fit the control period dt (rates must divide\n"
        "1/dt) or the estimator's parameters are invalid for the model.");

    // The registered channels (sensing/sensor_channels.hpp): {name: on by default}, in list order.
    py::dict channels;
    for (const SensorChannelInfo& c : kSensorChannels) channels[c.name] = c.enabled;
    m.attr("SENSOR_CHANNELS") = channels;

    py::class_<Sensor> sensor(m, "Sensor", "Pose (and velocity) sensor: rate, noise, bias, delay, dropouts (seeded).");
    sensor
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
        .def(
            "sample_channels",
            [](Sensor& s, std::size_t k, const Arr& eta, const Arr& nu) {
                Measurement m;
                const Status st = s.sample(k, VesselState{eta, nu}, m);
                py::dict d;
#define SHIPBS_SENSOR_CHANNEL_SAMPLE(member, value, measured, on, wrapped, dropped, doc, unit) \
    d[#member] = m.has_##member ? py::object(copy_out(m.value)) : py::object(py::none());
                SHIPBS_SENSOR_CHANNELS(SHIPBS_SENSOR_CHANNEL_SAMPLE)
#undef SHIPBS_SENSOR_CHANNEL_SAMPLE
                return py::make_tuple(d, static_cast<int>(st));
            },
            py::arg("k"), py::arg("eta"), py::arg("nu"),
            "sample() with every registered channel: ({channel: its sample or None}, status).");
    // <channel>_period: control samples between two samples of each registered channel.
    for (std::size_t i = 0; i < kSensorChannelCount; ++i) {
        const auto channel = static_cast<SensorChannel>(i);
        sensor.def_property_readonly(
            (std::string(kSensorChannels[i].name) + "_period").c_str(),
            [channel](const Sensor& s) { return s.period(channel); },
            (std::string("Control samples between two samples of the ") + kSensorChannels[i].name + " channel.")
                .c_str());
    }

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
        .def_property_readonly(
            "state",
            [](const ExtendedKalmanFilter& e) {
                return e.params().wave_filter ? copy_out(e.augmented_state()) : copy_out(e.state());
            },
            "[eta, nu, b] (9), with the wave filter [eta, nu, b, xi] (15; xi = [xi1_x, xi2_x, xi1_y, ...]).")
        .def_property_readonly(
            "covariance",
            [](const ExtendedKalmanFilter& e) {
                return e.params().wave_filter ? copy_out(e.augmented_covariance()) : copy_out(e.covariance());
            },
            "The covariance of state (9 x 9 or 15 x 15).")
        .def_property_readonly(
            "disturbance_noise", [](const ExtendedKalmanFilter& e) { return copy_out(e.disturbance_noise()); },
            "The q_b in use: q_b, or sized by (S-17) from disturbance_rate and the shortest pose interval seen.")
        .def_property_readonly("last_nis", &ExtendedKalmanFilter::last_nis,
                               "Normalized innovation squared of the last pose correction (S-16).");
    py::class_<PassiveObserver, StateEstimator>(m, "PassiveObserver")
        .def_property_readonly("gains",
                               [](const PassiveObserver& o) {
                                   return py::make_tuple(copy_out(o.gains().k2), copy_out(o.gains().k3),
                                                         copy_out(o.gains().k4));
                               })
        .def_property_readonly(
            "wave_gains",
            [](const PassiveObserver& o) {
                return py::make_tuple(copy_out(o.gains().k1_xi1), copy_out(o.gains().k1_xi2));
            },
            "K1 of (S-18): the gains of y~ onto xi1_hat and xi2_hat per axis (zero without the wave filter).")
        .def_property_readonly(
            "wave_state", [](const PassiveObserver& o) { return copy_out(o.wave_state()); },
            "[xi1_x, xi2_x, xi1_y, xi2_y, xi1_psi, xi2_psi] (zero without the wave filter).");

    m.def(
        "make_estimator",
        [](const SensingConfig& c, const VesselModel& model) { return make_estimator(c.estimator, model); },
        py::arg("config"), py::arg("model"), "The estimator of a SensingConfig on the given model.");
    m.def(
        "estimator_defaults",
        []() {
            py::dict d;
#define SHIPBS_ESTIMATOR_DEFAULTS(Kind, code, name, Params, member, Class) d[name] = shipbs_py::state(Params{});
            SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_DEFAULTS)
#undef SHIPBS_ESTIMATOR_DEFAULTS
            return d;
        },
        "The C++ defaults of each estimator's parameters: {kind: {name: array}} (their field lists).");
    // Which EstimatorConfig field holds each registered estimator's parameters (its member's
    // name, FieldsOf<EstimatorConfig>).
    py::dict fields_of;
#define SHIPBS_ESTIMATOR_FIELD(Kind, code, name, Params, member, Class) fields_of[name] = #member;
    SHIPBS_ESTIMATORS(SHIPBS_ESTIMATOR_FIELD)
#undef SHIPBS_ESTIMATOR_FIELD
    m.attr("ESTIMATOR_FIELDS") = fields_of;
    m.def(
        "coriolis_damping_jacobian",
        [](const VesselModel& model, const Arr& nu) { return copy_out(coriolis_damping_jacobian(model, nu)); },
        py::arg("model"), py::arg("nu"), "d/dnu of (C(nu) + D(nu)) nu, analytic.");
    m.def(
        "sized_disturbance_noise",
        [](const VesselModel& model, const Arr& rate_bound, const Arr& r_eta, double pose_period) {
            ParameterCheck c;
            for (int i = 0; i < 3 && c.ok(); ++i) {
                if (!(rate_bound[i] >= 0.0 && std::isfinite(rate_bound[i]))) {
                    c.parameter = "rate_bound[" + std::to_string(i) + "]";
                    c.message = c.parameter + " must be >= 0 and finite, got " + detail::format_value(rate_bound[i]);
                }
                if (c.ok() && !(r_eta[i] > 0.0 && std::isfinite(r_eta[i]))) {
                    c.parameter = "r_eta[" + std::to_string(i) + "]";
                    c.message = c.parameter + " must be > 0 and finite, got " + detail::format_value(r_eta[i]);
                }
            }
            if (c.ok() && !(pose_period > 0.0 && std::isfinite(pose_period))) {
                c.parameter = "pose_period";
                c.message = "pose_period must be > 0 and finite, got " + detail::format_value(pose_period);
            }
            c.throw_if_invalid();
            return copy_out(sized_disturbance_noise(model, rate_bound, r_eta, pose_period));
        },
        py::arg("model"), py::arg("rate_bound"), py::arg("r_eta"), py::arg("pose_period"),
        "The EKF's q_b of (S-17) for a disturbance rate bound [N/s, N/s, N m/s] and pose samples of\n"
        "variance r_eta every pose_period seconds (what disturbance_rate asks the filter to use).");
    m.def("wave_motion_std", &wave_motion_std, py::arg("sigma"), py::arg("relative_damping"), py::arg("peak_frequency"),
          "Stationary std of the simulator's wave motion per unit response (S-15): sqrt(pi lambda w0) sigma,\n"
          "model-scale numbers (wave_model_scale()); the EKF's wave_std is rao times this.");
    m.def(
        "passive_observer_gains",
        [](const VesselModel& model, const Arr& bandwidth) {
            const PassiveObserverGains g = passive_observer_gains(model, bandwidth);
            return py::make_tuple(copy_out(g.k2), copy_out(g.k3), copy_out(g.k4));
        },
        py::arg("model"), py::arg("bandwidth"), "(k2, k3, k4) of the triple-pole tuning rule.");
}
