#include "devices/operator_feedback.h"

#include <stdexcept>

namespace teletwin {

int OperatorFeedback::Declare(const std::string& name) {
  if (name.empty()) throw std::logic_error("operator feedback: empty channel name");
  if (Find(name) >= 0) throw std::logic_error("operator feedback: channel '" + name + "' declared twice");
  names_.push_back(name);
  values_.push_back(0.0);
  return static_cast<int>(names_.size()) - 1;
}

int OperatorFeedback::Declare3(const std::string& name) {
  const int i = Declare(name + ".x");
  Declare(name + ".y");
  Declare(name + ".z");
  return i;
}

int OperatorFeedback::Find(std::string_view name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

int OperatorFeedback::Find3(std::string_view name) const {
  const int i = Find(std::string(name) + ".x");
  if (i < 0 || i + 2 >= static_cast<int>(names_.size())) return -1;
  if (names_[i + 1] != std::string(name) + ".y" || names_[i + 2] != std::string(name) + ".z") return -1;
  return i;
}

}  // namespace teletwin
