#pragma once
// H3 from a Python callable: a FutureReturnModel that cuts every candidate's
// state with scout::learn::extractState (the layout the shipped models and
// `scout dataset` use), stacks them into one float32 numpy array
// [n, 2, 50, 50] and calls the callable once per decision, with the GIL held.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "scout/heuristic/future_return.hpp"

namespace scout::python {

namespace py = pybind11;

class PythonFutureReturn final : public FutureReturnModel {
 public:
  /// `callable` maps a float32 array [n, 2, 50, 50] (0 / 1) to n numbers (any
  /// array-like of n or n x 1 values, a torch tensor included); `d` is the
  /// state size [cells]. Throws ValueError for a bad d or a non-callable.
  PythonFutureReturn(py::object callable, int d);
  ~PythonFutureReturn() override;
  PythonFutureReturn(const PythonFutureReturn&) = delete;
  PythonFutureReturn& operator=(const PythonFutureReturn&) = delete;

  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] int d() const noexcept { return d_; }
  /// Called from C++ with or without the GIL; takes it for the call. A Python
  /// exception from the callable propagates as py::error_already_set.
  void predict(const Belief& belief, std::span<const Candidate> candidates,
               std::span<double> h3) override;

 private:
  py::object callable_;
  int d_;
  std::string name_;
  std::vector<float> states_;
};

}  // namespace scout::python
