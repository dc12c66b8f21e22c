#pragma once
// Scene entries declared once, bound to the member that holds their value
// (ParameterHandler::add_parameter, as deal.II's step-69 does): the member's
// initializer is the default, parse_input() writes the value read into the member,
// and each settings class then only checks what it holds.

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/point.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rc_fdem
{
  namespace internal
  {
    // Bit for bit: a default must not move in its last bits on its way through text.
    inline bool
    same_value(const double a, const double b)
    {
      return std::memcmp(&a, &b, sizeof(double)) == 0;
    }

    template <int dim>
    bool
    same_value(const dealii::Tensor<1, dim> &a, const dealii::Tensor<1, dim> &b)
    {
      for (unsigned int d = 0; d < dim; ++d)
        if (!same_value(a[d], b[d]))
          return false;
      return true;
    }

    template <int dim>
    bool
    same_value(const dealii::Point<dim> &a, const dealii::Point<dim> &b)
    {
      return same_value<dim>(static_cast<const dealii::Tensor<1, dim> &>(a),
                             static_cast<const dealii::Tensor<1, dim> &>(b));
    }

    template <typename T>
    bool
    same_value(const T &a, const T &b)
    {
      return a == b;
    }

    [[noreturn]] inline void
    default_changed(const std::string &entry, const std::string &text)
    {
      throw std::logic_error("the default of '" + entry +
                             "' does not read back from its text '" + text +
                             "' to the member's initial value: give the text with every "
                             "digit it needs");
    }
  } // namespace internal

  /**
   * ParameterHandler::add_parameter(entry, member, documentation, pattern), and a
   * check that the default read back is the member's initial value bit for bit:
   * deal.II 9.4 writes the default with six digits and reads it back at once
   * (deal.II issue 13970), which would change 0.1234567 without a word. Throws
   * std::logic_error then (a fault of the declaration, not of the scene).
   */
  template <typename T>
  void
  add_parameter(dealii::ParameterHandler &prm, const std::string &entry, T &member,
                const std::string &documentation, const dealii::Patterns::PatternBase &pattern)
  {
    const T initial = member;
    prm.add_parameter(entry, member, documentation, pattern);
    if (!internal::same_value(member, initial))
      internal::default_changed(entry, prm.get(entry));
  }

  /**
   * The same with the default written as `default_text`, for numbers that deal.II
   * would list differently ("30e9" as "3e+10", "1e-3" as "0.001"): the listing and a
   * scene's parsed entries (hashed into checkpoints) keep their text. The text must
   * read back to the member's initial value bit for bit (else std::logic_error), so
   * the initializer stays the one default.
   */
  template <typename T>
  void
  add_parameter(dealii::ParameterHandler &prm, const std::string &entry, T &member,
                const std::string &documentation, const dealii::Patterns::PatternBase &pattern,
                const std::string &default_text)
  {
    const T initial = member;
    prm.declare_entry(entry, default_text, pattern, documentation);
    const std::shared_ptr<const dealii::Patterns::PatternBase> p = pattern.clone();
    // run at once with the default, then by parse_input() with the value read
    prm.add_action(entry, [&member, p](const std::string &value) {
      member = dealii::Patterns::Tools::Convert<T>::to_value(value, *p);
    });
    if (!internal::same_value(member, initial))
      internal::default_changed(entry, default_text);
  }

  /**
   * An entry 'x, y' (two numbers) bound to two members, e.g. a velocity kept as
   * velocity_x and velocity_y.
   */
  inline void
  add_pair(dealii::ParameterHandler &prm, const std::string &entry, double &x, double &y,
           const std::string &documentation)
  {
    using Convert = dealii::Patterns::Tools::Convert<dealii::Point<2>>;
    const dealii::Patterns::List pattern(dealii::Patterns::Double(), 2, 2, ",");
    const dealii::Point<2>       initial(x, y);
    const std::string            text = Convert::to_string(initial, pattern);
    prm.declare_entry(entry, text, pattern, documentation);
    const std::shared_ptr<const dealii::Patterns::PatternBase> p = pattern.clone();
    prm.add_action(entry, [&x, &y, p](const std::string &value) {
      const dealii::Point<2> v = Convert::to_value(value, *p);
      x = v[0], y = v[1];
    });
    if (!internal::same_value(dealii::Point<2>(x, y), initial))
      internal::default_changed(entry, text);
  }

  /**
   * A Selection entry bound to an enum member: `choices` are the names a scene may
   * write, in the order of the listing, each with its value; the default is the name
   * of the member's initial value.
   */
  template <typename Enum>
  void
  add_selection(dealii::ParameterHandler &prm, const std::string &entry, Enum &member,
                const std::vector<std::pair<std::string, Enum>> &choices,
                const std::string                               &documentation)
  {
    std::string names, default_name;
    for (const auto &[name, value] : choices)
      {
        names += (names.empty() ? "" : "|") + name;
        if (value == member && default_name.empty())
          default_name = name;
      }
    if (default_name.empty())
      throw std::logic_error("the default of '" + entry +
                             "' is none of its choices");
    prm.declare_entry(entry, default_name, dealii::Patterns::Selection(names), documentation);
    // the pattern has matched: the value is one of the names
    prm.add_action(entry, [&member, choices](const std::string &value) {
      for (const auto &[name, v] : choices)
        if (name == value)
          member = v;
    });
  }

  /**
   * A MultipleSelection entry bound to one flag per name ('Directions = x, y'): the
   * default lists the names whose flag is set.
   */
  inline void
  add_flags(dealii::ParameterHandler &prm, const std::string &entry,
            const std::vector<std::pair<std::string, bool *>> &flags,
            const std::string                                 &documentation)
  {
    std::string names, default_names;
    for (const auto &[name, flag] : flags)
      {
        names += (names.empty() ? "" : "|") + name;
        if (*flag)
          default_names += (default_names.empty() ? "" : ", ") + name;
      }
    prm.declare_entry(entry, default_names, dealii::Patterns::MultipleSelection(names),
                      documentation);
    prm.add_action(entry, [flags](const std::string &value) {
      const auto listed = dealii::Utilities::split_string_list(value, ',');
      for (const auto &[name, flag] : flags)
        *flag = std::find(listed.begin(), listed.end(), name) != listed.end();
    });
  }
} // namespace rc_fdem
