#pragma once
// Shared pieces of the scout Python extension: numpy conversions with checks,
// the Ctrl-C watcher and the per-file module initialisers.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/grid/grid.hpp"

namespace scout::python {

namespace py = pybind11;

using CellArray = py::array_t<std::uint8_t, py::array::c_style>;

/// A uint8 array of shape (height, width) with values 0 (unknown), 1 (free)
/// and 2 (occupied) as a grid; ValueError naming `what` and what was expected
/// otherwise. `allow_unknown` false refuses 0.
Grid<CellState> gridFromArray(const py::handle& array, const char* what, bool allow_unknown);
/// A copy of a grid as a (height, width) uint8 array.
CellArray arrayFromGrid(const Grid<CellState>& grid);
/// A copy of a 0/1 mask as a (height, width) uint8 array.
CellArray arrayFromMask(const Mask& mask);
/// Cells as an int32 array of shape (n, 2), columns x, y.
py::array_t<std::int32_t> cellsArray(const std::vector<Cell>& cells);
/// (x, y) from any 2-sequence of ints; ValueError naming `what` otherwise.
Cell cellFromObject(const py::handle& object, const char* what);

/// Thrown from inside a C++ loop when Python has an exception pending (Ctrl-C,
/// or an error raised by a Python H3 model): the loop unwinds, and the binding
/// re-raises the Python exception.
struct PythonErrorPending {};

/// Checks for Ctrl-C from a loop that runs without the GIL, on the thread that
/// called into the extension (the only one Python delivers signals to): at most
/// every `interval`, it takes the GIL and runs the signal handlers; a pending
/// KeyboardInterrupt throws PythonErrorPending.
class InterruptWatch {
 public:
  explicit InterruptWatch(std::chrono::milliseconds interval = std::chrono::milliseconds(50))
      : interval_(interval), next_(std::chrono::steady_clock::now() + interval) {}
  void poll();

 private:
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point next_;
};

/// An episode observer that polls an InterruptWatch after every step.
class InterruptObserver final : public EpisodeObserver {
 public:
  explicit InterruptObserver(EpisodeObserver* inner = nullptr) : inner_(inner) {}
  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t step) override;
  void onStep(const Belief& belief, Cell agent, std::int64_t step, std::size_t covered,
              std::size_t coverable) override;
  void onEnd(const Belief& belief, Cell agent, const EpisodeRecord& record) override;

 private:
  EpisodeObserver* inner_;
  InterruptWatch watch_;
};

void initMaps(py::module_& m);
void initEpisodes(py::module_& m);
void initEnvs(py::module_& m);
void initExperiments(py::module_& m);
void initDistributed(py::module_& m);

}  // namespace scout::python
