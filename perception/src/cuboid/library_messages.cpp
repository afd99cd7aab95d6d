#include "baseplan/perception/library_messages.h"

#include <pcl/console/print.h>

namespace baseplan::perception {

void silenceLibraryMessages() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

}  // namespace baseplan::perception
