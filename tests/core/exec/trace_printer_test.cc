// Tests for core/exec/trace_printer.cc.
#include "core/exec/trace_printer.h"

#include <gtest/gtest.h>

#include <sstream>

namespace mend::core {
namespace {

TraceEvent Event(EventKind kind, std::string text, std::string label = "") {
  TraceEvent event;
  event.kind = kind;
  event.text = std::move(text);
  event.node_label = std::move(label);
  return event;
}

TEST(TracePrinterTest, UsesTheThesisMessageNotation) {
  TraceEvent transition = Event(EventKind::kTransition, "", "NODE-B");
  transition.from = Activity::kActionInterpreter;
  transition.to = Activity::kExecute;
  EXPECT_EQ(TracePrinter::FormatEvent(transition), "MEND  ACTION-INTERPRETER -> EXECUTE  NODE-B");
  EXPECT_EQ(TracePrinter::FormatEvent(Event(EventKind::kPrimitiveSent, "(ARM GRASP)")),
            "  --> (ARM GRASP)");
  EXPECT_EQ(TracePrinter::FormatEvent(Event(EventKind::kCompletionReceived, "[ARM SATURATION]")),
            "  <-- [ARM SATURATION]");
  EXPECT_EQ(TracePrinter::FormatEvent(Event(EventKind::kUnverified, "GRASPABLE(ROCK1)", "NODE-C")),
            "      (UNVERIFIED NODE-C GRASPABLE(ROCK1))");
  EXPECT_EQ(TracePrinter::FormatEvent(Event(EventKind::kFailure, "postcondition X", "NODE-C")),
            "  !!  NODE-C FAILED: postcondition X");
}

TEST(TracePrinterTest, TransitionsCanBeLeftOut) {
  std::ostringstream out;
  TracePrinter printer(out, /*transitions=*/false);
  printer.OnEvent(Event(EventKind::kTransition, ""));
  printer.OnEvent(Event(EventKind::kPrimitiveSent, "(EYE LOCATE ROCK1)"));
  EXPECT_EQ(out.str(), "  --> (EYE LOCATE ROCK1)\n");
}

}  // namespace
}  // namespace mend::core
