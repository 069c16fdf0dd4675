// The scout extension module (scout._scout): exceptions and the submodules'
// bindings. The package's public face is python/scout/__init__.py.
#include "common.hpp"
#include "scout/core/error.hpp"

namespace scout::python {

void InterruptWatch::poll() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  next_ = now + interval_;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw PythonErrorPending{};
}

void InterruptObserver::onDecision(const Decision& decision, const Belief& belief, Cell agent,
                                   std::int64_t step) {
  if (inner_) inner_->onDecision(decision, belief, agent, step);
  watch_.poll();
}

void InterruptObserver::onStep(const Belief& belief, Cell agent, std::int64_t step,
                               std::size_t covered, std::size_t coverable) {
  if (inner_) inner_->onStep(belief, agent, step, covered, coverable);
  watch_.poll();
}

void InterruptObserver::onEnd(const Belief& belief, Cell agent, const EpisodeRecord& record) {
  if (inner_) inner_->onEnd(belief, agent, record);
}

}  // namespace scout::python

PYBIND11_MODULE(_scout, m) {
  namespace py = pybind11;
  using namespace scout::python;
  m.doc() = "scout's C++ core: maps, episodes, environments, experiments";

  // scout::ParameterError (a bad parameter) -> ValueError with the CLI's
  // message; scout::ParseError (a bad file) -> scout.ParseError, a ValueError
  // whose message starts with FILE:LINE; other scout::Error -> scout.Error.
  static py::exception<scout::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<scout::ParseError> parse_error(m, "ParseError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const PythonErrorPending&) {
      // The Python error (KeyboardInterrupt) is already set on this thread.
      return;
    } catch (const scout::ParameterError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const scout::ParseError& e) {
      py::object err = py::reinterpret_borrow<py::object>(parse_error.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      PyErr_SetObject(parse_error.ptr(), err.ptr());
    } catch (const scout::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  initMaps(m);
  initEpisodes(m);
  initEnvs(m);
  initExperiments(m);
  initDistributed(m);
}
