#pragma once
// The console messages of the libraries perception uses inside (PCL).
//
// PCL prints its own diagnostics on stderr for failures that our results already report: on a
// depth crop whose points are collinear, fitPlane's RANSAC prints "Sample points too similar or
// collinear!" once per sample (up to PlaneFitOptions::max_iterations lines, 1000 by default),
// then "RANSAC found no model.", while PlaneFitResult says "RANSAC found no plane". PCL's
// verbosity is one setting for the whole process, so the library leaves it alone; the program
// that owns stderr decides. Every tool of apps/ that perceives turns these messages off at start,
// so that --quiet means quiet; Python scripts can call
// baseplan.perception.silence_library_messages().

namespace baseplan::perception {

/// Turns off PCL's console messages (errors and warnings included) for the whole process: sets
/// PCL's verbosity to pcl::console::L_ALWAYS. Idempotent; call it before perception runs, not
/// while other threads use PCL.
void silenceLibraryMessages();

}  // namespace baseplan::perception
