// A flag of bounded numeric settings, "KEY=VALUE,KEY=VALUE" (`parkrl drive
// --tracker`, `--traffic`): each key names one setting with its bounds,
// and every refusal names the flag, the key and the value.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace parkrl {

struct NumberKey {
  const char* name;
  double lo;
  double hi;
  bool integer = false;  // a count or a 0/1 switch
};

// For each pair of `text` (empty: none), set(index into keys, value).
// Throws InputError for an unknown key, a malformed pair or a value out of
// its bounds (or not whole, for an integer key).
void parse_key_values(const std::string& flag, const std::string& text, const std::vector<NumberKey>& keys,
                      const std::function<void(size_t key, double value)>& set);

// "name [lo, hi], ...", for the help text and the errors.
std::string describe_keys(const std::vector<NumberKey>& keys);

// The keys of a flag's table, whose entries each hold theirs as `key`.
template <class Entry>
std::vector<NumberKey> number_keys_of(const std::vector<Entry>& table) {
  std::vector<NumberKey> keys;
  keys.reserve(table.size());
  for (const Entry& entry : table) keys.push_back(entry.key);
  return keys;
}

// A flag's entry that sets one setting of a Config.
template <class Config>
struct SettingKey {
  NumberKey key;
  std::function<void(Config&, double)> set;
};

// `base` with the settings of `text` set by the table's entries; throws as
// parse_key_values does.
template <class Config>
Config apply_key_values(const std::string& flag, const std::string& text,
                        const std::vector<SettingKey<Config>>& table, Config base) {
  parse_key_values(flag, text, number_keys_of(table), [&](size_t key, double value) { table[key].set(base, value); });
  return base;
}

}  // namespace parkrl
