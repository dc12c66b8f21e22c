// checkpoint_tamper: makes the damaged checkpoints of the app.restart.corrupt.* tests.
//   checkpoint_tamper set-u32 FILE DATASET VALUE   overwrite a one-element 32-bit dataset
//   checkpoint_tamper set-u64 FILE DATASET VALUE   the same, 64 bits
//   checkpoint_tamper foreign FILE                 an HDF5 file that is not an rc_fdem checkpoint
#include <hdf5.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

int
main(int argc, char **argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "foreign" && argc == 3)
    {
      const hid_t   file  = H5Fcreate(argv[2], H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
      const hsize_t n     = 3;
      const double  v[3]  = {1, 2, 3};
      const hid_t   space = H5Screate_simple(1, &n, nullptr);
      const hid_t   set = H5Dcreate2(file, "temperature", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT);
      const bool ok = file >= 0 && set >= 0 &&
                      H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0;
      H5Dclose(set), H5Sclose(space), H5Fclose(file);
      return ok ? 0 : 1;
    }
  if ((mode == "set-u32" || mode == "set-u64") && argc == 5)
    {
      const hid_t   file  = H5Fopen(argv[2], H5F_ACC_RDWR, H5P_DEFAULT);
      const hid_t   set   = file >= 0 ? H5Dopen2(file, argv[3], H5P_DEFAULT) : -1;
      std::uint64_t value = std::strtoull(argv[4], nullptr, 10);
      std::uint32_t small = static_cast<std::uint32_t>(value);
      const bool    ok =
        set >= 0 && (mode == "set-u32" ?
                       H5Dwrite(set, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, &small) :
                       H5Dwrite(set, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value)) >= 0;
      if (set >= 0)
        H5Dclose(set);
      if (file >= 0)
        H5Fclose(file);
      return ok ? 0 : 1;
    }
  std::fprintf(stderr, "usage: checkpoint_tamper set-u32|set-u64 FILE DATASET VALUE | foreign FILE\n");
  return 2;
}
