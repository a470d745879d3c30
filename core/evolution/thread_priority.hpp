#pragma once
// Letting the evolution's threads yield to the UI thread.

namespace gac::evolution {

/// Makes the calling thread (and threads it creates later, which inherit it) `increment`
/// nicer; returns false if the system refused. Linux: setpriority on the thread id.
bool lowerCurrentThreadPriority(int increment);

}  // namespace gac::evolution
