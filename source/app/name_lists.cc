#include <rc_fdem/app/name_lists.h>
#include <rc_fdem/base/input_error.h>

#include <deal.II/base/utilities.h>

namespace rc_fdem::app
{
  std::vector<std::string>
  split_list(const std::string &list)
  {
    return dealii::Utilities::split_string_list(list, ',');
  }

  std::vector<std::string>
  checked_names(const std::string &list, const std::string &entry, const std::string &file)
  {
    auto names = split_list(list);
    for (unsigned int i = 0; i < names.size(); ++i)
      for (unsigned int j = 0; j < i; ++j)
        if (names[i] == names[j])
          throw InputError(file, entry, "the name '" + names[i] + "' is listed twice");
    return names;
  }
} // namespace rc_fdem::app
