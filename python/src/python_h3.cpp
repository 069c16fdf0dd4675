#include "python_h3.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>

#include "scout/learn/state.hpp"

namespace scout::python {

PythonFutureReturn::PythonFutureReturn(py::object callable, int d)
    : callable_(std::move(callable)), d_(d) {
  learn::validateStateSize(d);
  if (!PyCallable_Check(callable_.ptr())) {
    throw py::value_error(
        "model: expected a model file path or a callable mapping float32 [n, 2, "
        "50, 50] to [n], got " +
        py::repr(callable_).cast<std::string>());
  }
  name_ = "python:" + py::repr(callable_).cast<std::string>();
}

PythonFutureReturn::~PythonFutureReturn() {
  // The callable's reference may be dropped from a thread without the GIL.
  py::gil_scoped_acquire gil;
  callable_ = py::object();
}

void PythonFutureReturn::predict(const Belief& belief, std::span<const Candidate> candidates,
                                 std::span<double> h3) {
  const std::size_t n = candidates.size();
  if (n == 0) return;
  states_.resize(n * learn::kStateValues);
  for (std::size_t i = 0; i < n; ++i) {
    learn::extractState(
        belief, candidates[i], d_,
        std::span<float>(states_.data() + i * learn::kStateValues, learn::kStateValues));
  }
  py::gil_scoped_acquire gil;
  py::array_t<float> batch({static_cast<py::ssize_t>(n), py::ssize_t{learn::kStateChannels},
                            py::ssize_t{learn::kStateSide}, py::ssize_t{learn::kStateSide}});
  std::memcpy(batch.mutable_data(), states_.data(), states_.size() * sizeof(float));
  py::object result = callable_(batch);
  // A torch tensor (or anything with detach / numpy) becomes a numpy array.
  if (py::hasattr(result, "detach")) result = result.attr("detach")().attr("cpu")().attr("numpy")();
  const auto values =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
  if (!values || static_cast<std::size_t>(values.size()) != n ||
      !(values.ndim() == 1 || (values.ndim() == 2 && values.shape(1) == 1))) {
    PyErr_Clear();
    throw py::value_error("H3 model " + name_ + ": expected " + std::to_string(n) +
                          " values (shape [n] or [n, 1]) for a batch of " + std::to_string(n) +
                          ", got " + py::repr(result).cast<std::string>().substr(0, 200));
  }
  const double* v = values.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      throw py::value_error("H3 model " + name_ + ": returned a non-finite value for candidate " +
                            std::to_string(i));
    }
    h3[i] = v[i];
  }
}

}  // namespace scout::python
