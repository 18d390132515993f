#pragma once
// Self-registering plugins, in the manner of ASPECT: every plugin registers itself at the bottom
// of its own .cc with FRACAS_REGISTER_PLUGIN; the registry builds the Patterns::Selection for the
// .prm and declares each plugin's parameters in its own subsection. Adding a plugin never means
// editing a central list.
#include <deal.II/base/parameter_handler.h>

#include <fracas/core/input_error.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace fracas
{
  template <class Interface>
  class PluginRegistry
  {
  public:
    struct Entry
    {
      std::string                                          description;
      std::function<void(dealii::ParameterHandler &)>      declare_parameters;
      std::function<std::unique_ptr<Interface>()>          create;
    };

    static PluginRegistry &instance()
    {
      static PluginRegistry registry;
      return registry;
    }

    /** Returns true so that registration can initialize a namespace-scope constant. */
    bool add(const std::string &name,
             const std::string &description,
             std::function<void(dealii::ParameterHandler &)> declare,
             std::function<std::unique_ptr<Interface>()>     create)
    {
      if (entries.count(name) != 0)
        throw std::logic_error("fracas: plugin name registered twice: " + name);
      entries[name] = Entry{description, std::move(declare), std::move(create)};
      return true;
    }

    bool has(const std::string &name) const { return entries.count(name) != 0; }

    /** "a|b|c" for Patterns::Selection. */
    std::string selection() const
    {
      std::string s;
      for (const auto &e : entries)
        s += (s.empty() ? "" : "|") + e.first;
      return s;
    }

    /** Each plugin's parameters in a subsection named after the plugin (first letter upper). */
    void declare_all(dealii::ParameterHandler &prm) const
    {
      for (const auto &e : entries)
        if (e.second.declare_parameters)
          {
            prm.enter_subsection(subsection_name(e.first));
            e.second.declare_parameters(prm);
            prm.leave_subsection();
          }
    }

    std::unique_ptr<Interface> create(const std::string &name, const std::string &parameter) const
    {
      const auto it = entries.find(name);
      if (it == entries.end())
        throw InputError(parameter, "no plugin named '" + name + "'; known: " + selection());
      return it->second.create();
    }

    const std::map<std::string, Entry> &all() const { return entries; }

    static std::string subsection_name(const std::string &name)
    {
      std::string s = name;
      if (!s.empty() && s[0] >= 'a' && s[0] <= 'z')
        s[0] = static_cast<char>(s[0] - 'a' + 'A');
      return s;
    }

  private:
    std::map<std::string, Entry> entries;
  };
} // namespace fracas

#define FRACAS_PLUGIN_CAT2(a, b) a##b
#define FRACAS_PLUGIN_CAT(a, b) FRACAS_PLUGIN_CAT2(a, b)

/** Register Class (default-constructible, with static declare_parameters) under name. */
#define FRACAS_REGISTER_PLUGIN(Interface, Class, name, description)                        \
  namespace                                                                                \
  {                                                                                        \
    const bool FRACAS_PLUGIN_CAT(fracas_registered_, __COUNTER__) =                           \
      ::fracas::PluginRegistry<Interface>::instance().add(                                 \
        name,                                                                              \
        description,                                                                       \
        [](dealii::ParameterHandler &prm) { Class::declare_parameters(prm); },             \
        []() -> std::unique_ptr<Interface> { return std::make_unique<Class>(); });        \
  }
