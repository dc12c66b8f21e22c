#pragma once
// An HDF5 checkpoint file as a tree of named one-dimensional datasets
// (doc/checkpoint_restart.md). Numbers keep their native HDF5 type; records of
// trivially copyable structs are stored as bytes with their record size, so a struct
// that gains a field gives a clear "record size" error instead of garbage.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace rc_fdem::checkpoint
{
  /** A checkpoint that cannot be read or written; the text says what and where. */
  class CheckpointError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  namespace detail
  {
    // The element kinds a dataset may hold; records are bytes.
    enum class Kind
    {
      f64,
      u32,
      u64,
      u8,
      record
    };
    template <typename T>
    constexpr Kind
    kind_of()
    {
      if constexpr (std::is_same_v<T, double>)
        return Kind::f64;
      else if constexpr (std::is_same_v<T, unsigned int>)
        return Kind::u32;
      else if constexpr (std::is_same_v<T, unsigned long> || std::is_same_v<T, std::uint64_t>)
        return Kind::u64;
      else if constexpr (std::is_same_v<T, unsigned char> || std::is_same_v<T, char>)
        return Kind::u8;
      else
        {
          static_assert(std::is_trivially_copyable_v<T>, "checkpoint records must be trivially copyable");
          return Kind::record;
        }
    }
  } // namespace detail

  /**
   * Writes one checkpoint file. Names are paths ('contact/pair_key'); the groups on
   * the way are made as needed. Throws CheckpointError. Not thread-safe: called from
   * the time loop between steps, never inside it.
   */
  class CheckpointWriter
  {
  public:
    explicit CheckpointWriter(const std::string &file);
    ~CheckpointWriter();
    CheckpointWriter(const CheckpointWriter &) = delete;
    CheckpointWriter &
    operator=(const CheckpointWriter &) = delete;

    template <typename T>
    void
    write(const std::string &name, const std::vector<T> &values)
    {
      write_raw(name, detail::kind_of<T>(), sizeof(T), values.size(), values.data());
    }
    template <typename T>
    void
    write(const std::string &name, const T &value)
    {
      write_raw(name, detail::kind_of<T>(), sizeof(T), 1, &value);
    }
    void
    write(const std::string &name, const std::string &text)
    {
      write_raw(name, detail::Kind::u8, 1, text.size(), text.data());
    }

    /** Flushes and closes; the file is complete only after this returned. */
    void
    close();

    const std::string &
    file_name() const
    {
      return file;
    }

  private:
    void
    write_raw(const std::string &name, detail::Kind kind, std::size_t element_size, std::size_t n,
              const void *data);

    std::string  file;
    std::int64_t handle = -1;
  };

  /** Reads a checkpoint file written by CheckpointWriter. Throws CheckpointError. */
  class CheckpointReader
  {
  public:
    /** Opens `file`; says whether it is missing, not HDF5 or damaged. */
    explicit CheckpointReader(const std::string &file);
    ~CheckpointReader();
    CheckpointReader(const CheckpointReader &) = delete;
    CheckpointReader &
    operator=(const CheckpointReader &) = delete;

    bool
    has(const std::string &name) const;

    template <typename T>
    void
    read(const std::string &name, std::vector<T> &values) const
    {
      values.resize(size_of(name, detail::kind_of<T>(), sizeof(T)));
      read_raw(name, detail::kind_of<T>(), sizeof(T), values.size(), values.data());
    }
    /** Reads a dataset that must hold exactly `expected` elements. */
    template <typename T>
    void
    read_sized(const std::string &name, std::vector<T> &values, const std::size_t expected) const
    {
      if (size_of(name, detail::kind_of<T>(), sizeof(T)) != expected)
        size_mismatch(name, expected);
      read(name, values);
    }
    template <typename T>
    T
    read_value(const std::string &name) const
    {
      T value{};
      if (size_of(name, detail::kind_of<T>(), sizeof(T)) != 1)
        size_mismatch(name, 1);
      read_raw(name, detail::kind_of<T>(), sizeof(T), 1, &value);
      return value;
    }
    std::string
    read_string(const std::string &name) const;

    const std::string &
    file_name() const
    {
      return file;
    }

  private:
    std::size_t
    size_of(const std::string &name, detail::Kind kind, std::size_t element_size) const;
    void
    read_raw(const std::string &name, detail::Kind kind, std::size_t element_size, std::size_t n,
             void *data) const;
    [[noreturn]] void
    size_mismatch(const std::string &name, std::size_t expected) const;

    std::string  file;
    std::int64_t handle = -1;
  };

  /** A CheckpointWriter/Reader with a group prefix: `Scope(w, "contact").write("x", v)`. */
  template <typename File>
  class Scope
  {
  public:
    Scope(File &file, std::string prefix)
      : file(file)
      , prefix(std::move(prefix) + "/")
    {}
    template <typename... Args>
    void
    write(const std::string &name, const Args &...args)
    {
      file.write(prefix + name, args...);
    }
    template <typename T>
    void
    read(const std::string &name, std::vector<T> &values) const
    {
      file.read(prefix + name, values);
    }
    template <typename T>
    void
    read_sized(const std::string &name, std::vector<T> &values, const std::size_t expected) const
    {
      file.read_sized(prefix + name, values, expected);
    }
    template <typename T>
    T
    read_value(const std::string &name) const
    {
      return file.template read_value<T>(prefix + name);
    }
    /** Reads into `value`, deducing the type. */
    template <typename T>
    void
    get(const std::string &name, T &value) const
    {
      value = read_value<T>(name);
    }

  private:
    File       &file;
    std::string prefix;
  };
} // namespace rc_fdem::checkpoint
