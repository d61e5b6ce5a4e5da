#include "solver/hr/hierarchy_bytes.h"

namespace strad {

uint64_t HierarchyBytes::total() const {
  uint64_t sum = 0;
  forEachField([&sum](const char*, uint64_t bytes) { sum += bytes; }, *this);
  return sum;
}

}  // namespace strad
