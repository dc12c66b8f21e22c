#include <rc_fdem/checkpoint/checkpoint_file.h>

#include <hdf5.h>

#include <filesystem>

namespace rc_fdem::checkpoint
{
  namespace
  {
    static_assert(sizeof(hid_t) == sizeof(std::int64_t));

    // HDF5 prints its own error stack by default; our messages say what went wrong.
    void
    silence_hdf5()
    {
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }

    hid_t
    memory_type(const detail::Kind kind)
    {
      switch (kind)
        {
          case detail::Kind::f64:
            return H5T_NATIVE_DOUBLE;
          case detail::Kind::u32:
            return H5T_NATIVE_UINT32;
          case detail::Kind::u64:
            return H5T_NATIVE_UINT64;
          default:
            return H5T_NATIVE_UINT8;
        }
    }

    const char *
    kind_name(const detail::Kind kind)
    {
      switch (kind)
        {
          case detail::Kind::f64:
            return "64-bit floating point numbers";
          case detail::Kind::u32:
            return "32-bit unsigned integers";
          case detail::Kind::u64:
            return "64-bit unsigned integers";
          case detail::Kind::u8:
            return "bytes";
          default:
            return "records";
        }
    }

    constexpr const char *record_size_attribute = "record_size";

    // Closes an HDF5 object at the end of a scope.
    struct Handle
    {
      hid_t id;
      herr_t (*closer)(hid_t);
      ~Handle()
      {
        if (id >= 0)
          closer(id);
      }
    };
  } // namespace

  CheckpointWriter::CheckpointWriter(const std::string &file)
    : file(file)
  {
    silence_hdf5();
    Handle creation{H5Pcreate(H5P_FILE_CREATE), H5Pclose};
    H5Pset_obj_track_times(creation.id, 0); // the root group's times
    handle = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, creation.id, H5P_DEFAULT);
    if (handle < 0)
      throw CheckpointError("cannot create the checkpoint file '" + file + "'");
  }

  CheckpointWriter::~CheckpointWriter()
  {
    if (handle >= 0)
      H5Fclose(handle);
  }

  void
  CheckpointWriter::write_raw(const std::string &name, const detail::Kind kind,
                              const std::size_t element_size, const std::size_t n, const void *data)
  {
    const bool    record = kind == detail::Kind::record;
    const hsize_t count  = record ? n * element_size : n;
    // no modification times in the objects: the same state gives the same bytes
    Handle groups{H5Pcreate(H5P_GROUP_CREATE), H5Pclose};
    H5Pset_obj_track_times(groups.id, 0);
    for (std::size_t slash = name.find('/'); slash != std::string::npos; slash = name.find('/', slash + 1))
      if (const std::string part = name.substr(0, slash); H5Lexists(handle, part.c_str(), H5P_DEFAULT) <= 0)
        Handle{H5Gcreate2(handle, part.c_str(), H5P_DEFAULT, groups.id, H5P_DEFAULT), H5Gclose};
    Handle space{H5Screate_simple(1, &count, nullptr), H5Sclose};
    Handle creation{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
    H5Pset_obj_track_times(creation.id, 0);
    Handle set{H5Dcreate2(handle, name.c_str(), memory_type(kind), space.id, H5P_DEFAULT, creation.id,
                          H5P_DEFAULT),
               H5Dclose};
    bool ok = set.id >= 0 && (count == 0 || H5Dwrite(set.id, memory_type(kind), H5S_ALL, H5S_ALL,
                                                      H5P_DEFAULT, data) >= 0);
    if (ok && record)
      {
        Handle             scalar{H5Screate(H5S_SCALAR), H5Sclose};
        Handle             attribute{H5Acreate2(set.id, record_size_attribute, H5T_NATIVE_UINT64,
                                                scalar.id, H5P_DEFAULT, H5P_DEFAULT),
                                     H5Aclose};
        const std::uint64_t size = element_size;
        ok = attribute.id >= 0 && H5Awrite(attribute.id, H5T_NATIVE_UINT64, &size) >= 0;
      }
    if (!ok)
      throw CheckpointError("cannot write dataset '" + name + "' to the checkpoint file '" + file +
                            "' (disk full?)");
  }

  void
  CheckpointWriter::close()
  {
    const herr_t flushed = H5Fflush(handle, H5F_SCOPE_GLOBAL);
    const herr_t closed  = H5Fclose(handle);
    handle               = -1;
    if (flushed < 0 || closed < 0)
      throw CheckpointError("cannot finish the checkpoint file '" + file + "' (disk full?)");
  }

  CheckpointReader::CheckpointReader(const std::string &file)
    : file(file)
  {
    silence_hdf5();
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
      throw CheckpointError("no such checkpoint file");
    const htri_t is_hdf5 = H5Fis_hdf5(file.c_str());
    if (is_hdf5 <= 0)
      throw CheckpointError("not an HDF5 file (not an rc_fdem checkpoint)");
    handle = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (handle < 0)
      throw CheckpointError("the HDF5 file cannot be opened: it is truncated or damaged");
  }

  CheckpointReader::~CheckpointReader()
  {
    if (handle >= 0)
      H5Fclose(handle);
  }

  bool
  CheckpointReader::has(const std::string &name) const
  {
    // every link on the way must exist before H5Lexists may be asked about the next
    for (std::size_t slash = name.find('/'); ; slash = name.find('/', slash + 1))
      {
        const std::string part = name.substr(0, slash);
        if (H5Lexists(handle, part.c_str(), H5P_DEFAULT) <= 0)
          return false;
        if (slash == std::string::npos)
          return true;
      }
  }

  std::size_t
  CheckpointReader::size_of(const std::string &name, const detail::Kind kind,
                            const std::size_t element_size) const
  {
    if (!has(name))
      throw CheckpointError("dataset '" + name + "' is missing (a checkpoint of another program version?)");
    Handle set{H5Dopen2(handle, name.c_str(), H5P_DEFAULT), H5Dclose};
    Handle type{set.id >= 0 ? H5Dget_type(set.id) : -1, H5Tclose};
    Handle space{set.id >= 0 ? H5Dget_space(set.id) : -1, H5Sclose};
    if (set.id < 0 || type.id < 0 || space.id < 0 || H5Sget_simple_extent_ndims(space.id) != 1)
      throw CheckpointError("dataset '" + name + "' cannot be read: the file is truncated or damaged");
    hsize_t count = 0;
    H5Sget_simple_extent_dims(space.id, &count, nullptr);
    const bool   record   = kind == detail::Kind::record;
    const auto   expected = record ? detail::Kind::u8 : kind;
    const bool   floating = expected == detail::Kind::f64;
    const size_t size     = record ? 1 : element_size;
    if (H5Tget_class(type.id) != (floating ? H5T_FLOAT : H5T_INTEGER) || H5Tget_size(type.id) != size)
      throw CheckpointError("dataset '" + name + "' does not hold " + kind_name(kind));
    if (!record)
      return count;
    std::uint64_t stored_size = 0;
    Handle        attribute{H5Aexists(set.id, record_size_attribute) > 0 ?
                              H5Aopen(set.id, record_size_attribute, H5P_DEFAULT) :
                              -1,
                            H5Aclose};
    if (attribute.id < 0 || H5Aread(attribute.id, H5T_NATIVE_UINT64, &stored_size) < 0)
      throw CheckpointError("dataset '" + name + "' has no record size");
    if (stored_size != element_size)
      throw CheckpointError("dataset '" + name + "' holds records of " + std::to_string(stored_size) +
                            " bytes, this program's are " + std::to_string(element_size) +
                            " bytes (a checkpoint of another program version)");
    if (count % element_size != 0)
      throw CheckpointError("dataset '" + name + "' is not a whole number of records");
    return count / element_size;
  }

  void
  CheckpointReader::read_raw(const std::string &name, const detail::Kind kind, const std::size_t,
                             const std::size_t n, void *data) const
  {
    if (n == 0)
      return;
    Handle set{H5Dopen2(handle, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0 || H5Dread(set.id, memory_type(kind), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      throw CheckpointError("dataset '" + name + "' cannot be read: the file is truncated or damaged");
  }

  void
  CheckpointReader::size_mismatch(const std::string &name, const std::size_t expected) const
  {
    throw CheckpointError("dataset '" + name + "' does not hold " + std::to_string(expected) +
                          " values as this scene needs (a checkpoint of another scene or mesh?)");
  }

  std::string
  CheckpointReader::read_string(const std::string &name) const
  {
    std::vector<char> text;
    read(name, text);
    return std::string(text.begin(), text.end());
  }
} // namespace rc_fdem::checkpoint
