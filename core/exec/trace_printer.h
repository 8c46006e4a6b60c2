// A `--trace` observer: one readable line per event, in the notation of thesis Fig 3.3 (messages
// to a module in round brackets, messages from it in square brackets), as REX's trace showed
// the flow of control and data between MEND and the operative modules.
#ifndef MEND_CORE_EXEC_TRACE_PRINTER_H_
#define MEND_CORE_EXEC_TRACE_PRINTER_H_

#include <ostream>

#include "core/exec/trace_event.h"

namespace mend::core {

class TracePrinter : public ExecutiveObserver {
 public:
  // Writes to `out`, which must outlive the printer. With `transitions` false, only messages,
  // checks, insertions, failures and the end are printed.
  explicit TracePrinter(std::ostream& out, bool transitions = true)
      : out_(out), transitions_(transitions) {}

  void OnEvent(const TraceEvent& event) override;

  // The line printed for `event` (without newline).
  static std::string FormatEvent(const TraceEvent& event);

 private:
  std::ostream& out_;
  bool transitions_;
};

}  // namespace mend::core

#endif  // MEND_CORE_EXEC_TRACE_PRINTER_H_
