// SPDX-License-Identifier: BSD-3-Clause
// How a long job (reading a file, correcting a recording, writing one) says how far it is
// and learns whether to go on, without knowing who listens: a VTK algorithm turns the
// reports into its progress events and its abort flag into a request to stop.
#ifndef JitterProgress_h
#define JitterProgress_h

#include <exception>
#include <functional>

namespace jitter
{

// Thrown out of a job whose listener asked it to stop. Not a failure: nothing is wrong
// with the input, and the job leaves nothing half done behind.
class Stopped : public std::exception
{
public:
  const char* what() const noexcept override { return "stopped on request"; }
};

class Progress
{
public:
  // Told the fraction done, from 0 to 1; returns false to stop the job.
  using Listener = std::function<bool(double fraction)>;

  Progress() = default;
  explicit Progress(Listener listener)
    : Listen(std::move(listener))
  {
  }

  // `done` of `total` units of work. The listener hears of it when the fraction has moved
  // by a step (1/200) since it last heard, so that a job may report as often as it likes
  // at no cost; asks it then whether to go on, and throws Stopped when not. From the
  // thread that runs the job only.
  void Report(double done, double total) const
  {
    if (!this->Listen || !(total > 0.0))
    {
      return;
    }
    const double fraction = done >= total ? 1.0 : done / total;
    if (fraction < this->Last + Step && fraction < 1.0)
    {
      return;
    }
    this->Last = fraction;
    if (!this->Listen(fraction))
    {
      throw Stopped();
    }
  }

  // Asks whether to go on, whatever the fraction; throws Stopped when not.
  void Check() const
  {
    if (this->Listen && !this->Listen(this->Last < 0.0 ? 0.0 : this->Last))
    {
      throw Stopped();
    }
  }

private:
  static constexpr double Step = 1.0 / 200.0;
  Listener Listen;
  mutable double Last = -1.0;
};

} // namespace jitter

#endif
