// libFuzzer target: the hydrodynamic database loader (config/hydro_db_file.h LoadHydroDatabase) on any file. The
// input is the file's bytes (NetCDF-4/HDF5 or classic NetCDF: libnetcdf tells them apart by the magic number),
// written to a scratch file. Checked besides "no crash, no sanitizer report, no exception": a failure has at
// least one diagnostic, each with a message and the file's name; a database that loads passes
// ValidateHydroDatabase, and writes and reads back with the same axes.
#include <cstdint>
#include <string>

#include "config/hydro_db_file.h"
#include "tests/fuzz/fuzz_util.h"

using shipsim::fuzz::Fail;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const shipsim::fuzz::ScratchFile in(".nc");
  static const shipsim::fuzz::ScratchFile out("_out.nc");
  const std::string& path = in.Write(data, size);
  try {
    const auto db = shipsim::config::LoadHydroDatabase(path);
    if (!db) {
      if (db.error().empty()) Fail("LoadHydroDatabase failed with no diagnostic");
      for (const auto& d : db.error()) {
        if (d.message.empty()) Fail("LoadHydroDatabase: a diagnostic without a message");
        if (d.file != path) Fail("LoadHydroDatabase: a diagnostic that does not name the file: " + d.file);
      }
      return 0;
    }
    const auto diags = shipsim::config::ValidateHydroDatabase(*db, path);
    if (!diags.empty()) Fail("a loaded database fails validation: " + shipsim::config::Format(diags.front()));
    const auto w = shipsim::config::WriteHydroDatabase(*db, out.path());
    if (!w) Fail("a loaded database does not write: " + w.error());
    const auto back = shipsim::config::LoadHydroDatabase(out.path());
    if (!back) Fail("a written database does not read back: " + shipsim::config::Format(back.error().front()));
    if (back->omega_radps != db->omega_radps || back->wave_direction_rad != db->wave_direction_rad ||
        back->forward_speed_mps != db->forward_speed_mps) {
      Fail("a database changed its axes on the way through a file");
    }
  } catch (const std::exception& e) {
    Fail(std::string("LoadHydroDatabase threw: ") + e.what());
  }
  return 0;
}
