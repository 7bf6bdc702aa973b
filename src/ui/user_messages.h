#pragma once
// The one place where the window turns errors of the core and of the renderer into words for
// the dentist. Every handler in the window calls it; nothing else formats an error. The core's
// message, lower-case as on the command line, starts its own line with a capital.

#include <QString>
#include <exception>

namespace vp {

/// A sentence or two saying what went wrong and what to check, from the exception's type and
/// its message (which already names the file, line or point).
QString userMessage(const std::exception& error);
/// The same for an exception caught as a pointer (a background run's); null gives "".
QString userMessage(std::exception_ptr error);
/// The core's message alone, as a sentence, without userMessage's opening line: for a handler
/// whose own words already say what was refused ("The scan … is refused, so nothing was
/// changed."), so that the refusal is said once.
QString errorDetail(const std::exception& error);

}  // namespace vp
