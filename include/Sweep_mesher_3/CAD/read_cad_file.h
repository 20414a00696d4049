// SPDX-License-Identifier: GPL-3.0-or-later
// STEP and BREP files in and out through OpenCASCADE: a STEP file's shape in the file's own
// length unit (named in the result), a BREP file's as it is (BREP carries no unit); clear
// errors for a file that is missing, unreadable, empty or holds no solid.
#ifndef SWEEP_MESHER_3_CAD_READ_CAD_FILE_H
#define SWEEP_MESHER_3_CAD_READ_CAD_FILE_H

#include <Sweep_mesher_3/CAD/internal/before_opencascade.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_SequenceOfPrinters.hxx>
#include <StepData_StepModel.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Shape.hxx>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {

struct Cad_file {
  TopoDS_Shape shape;
  std::string format;       // "STEP" or "BREP"
  std::string length_unit;  // the STEP file's length unit ("millimetre", "metre", "inch", ...); "" for BREP
};

namespace internal {

// Keeps OpenCASCADE quiet while it lives: the translators print statistics and parse errors
// through the default messenger and some messages straight on std::cout. Not thread-safe: the
// messenger and std::cout are global.
class Occ_quiet {
public:
  Occ_quiet() : printers_(Message::DefaultMessenger()->Printers()), cout_(std::cout.rdbuf(sink_.rdbuf())) {
    Message::DefaultMessenger()->ChangePrinters().Clear();
  }
  ~Occ_quiet() {
    std::cout.rdbuf(cout_);
    Message::DefaultMessenger()->ChangePrinters() = printers_;
  }
  Occ_quiet(const Occ_quiet&) = delete;
  Occ_quiet& operator=(const Occ_quiet&) = delete;

private:
  Message_SequenceOfPrinters printers_;
  std::ostringstream sink_;
  std::streambuf* cout_;
};

inline std::string lower_case(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// Millimetres per unit for the unit names STEP files use (SI with a prefix, or a conversion-
// based unit); 0 for a name not known here.
inline double millimetres_per_unit(const std::string& name) {
  const std::string n = lower_case(name);
  static const std::pair<const char*, double> table[] = {
      {"millimetre", 1.0},   {"millimeter", 1.0},  {"mm", 1.0},         {"centimetre", 10.0},
      {"centimeter", 10.0},  {"decimetre", 100.0}, {"decimeter", 100.0}, {"metre", 1000.0},
      {"meter", 1000.0},     {"m", 1000.0},        {"kilometre", 1e6},  {"kilometer", 1e6},
      {"micrometre", 1e-3},  {"micrometer", 1e-3}, {"micron", 1e-3},    {"nanometre", 1e-6},
      {"nanometer", 1e-6},   {"inch", 25.4},       {"in", 25.4},        {"foot", 304.8},
      {"ft", 304.8},         {"yard", 914.4},      {"mil", 0.0254},     {"thou", 0.0254},
      {"cm", 10.0},          {"km", 1e6},          {"um", 1e-3},        {"mile", 1609344.0},
      {"mi", 1609344.0},     {"uin", 2.54e-5}};
  for (const auto& [key, factor] : table)
    if (n == key) return factor;
  return 0;
}

inline std::string file_extension(const std::string& path) {
  return lower_case(std::filesystem::path(path).extension().string());
}

} // namespace internal

// Reads `path` by its extension (.step, .stp: STEP; .brep, .brp: BREP). The shape must hold at
// least one solid. Errors: io_error (missing, unreadable), parse_error (not STEP/BREP, empty,
// no solid), invalid_argument (an unknown extension).
inline Cad_file read_cad_file(const std::string& path) {
  const std::string ext = internal::file_extension(path);
  const auto fail = [&](Error_code code, const std::string& what) { throw Sweep_error(code, "'" + path + "': " + what); };
  const bool step = ext == ".step" || ext == ".stp";
  const bool brep = ext == ".brep" || ext == ".brp";
  if (!step && !brep) fail(Error_code::invalid_argument, "unknown CAD file extension '" + ext + "' (.step, .stp, .brep, .brp)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(Error_code::io_error, "cannot open the file");
    if (probe.peek() == std::ifstream::traits_type::eof()) fail(Error_code::parse_error, "the file is empty");
  }
  Cad_file result;
  const internal::Occ_quiet quiet;
  try {
    if (step) {
      result.format = "STEP";
      STEPControl_Reader reader;
      if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) fail(Error_code::parse_error, "not a readable STEP file");
      TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
      reader.FileUnits(lengths, angles, solid_angles);
      double factor = 1.0;
      if (lengths.Length() > 0) {
        result.length_unit = internal::lower_case(lengths(1).ToCString());
        factor = internal::millimetres_per_unit(result.length_unit);
        if (factor == 0) {
          factor = 1.0;
          result.length_unit = "millimetre (converted from the file's unit '" + result.length_unit + "')";
        }
      } else {
        result.length_unit = "millimetre (the file names no length unit)";
      }
      // Lengths come out in the file's unit: OpenCASCADE scales to this system unit (in mm).
      reader.SetSystemLengthUnit(factor);
      if (reader.NbRootsForTransfer() == 0) fail(Error_code::parse_error, "the STEP file holds no shape");
      reader.TransferRoots();
      if (reader.NbShapes() == 0) fail(Error_code::parse_error, "the STEP file holds no shape that OpenCASCADE can translate");
      result.shape = reader.OneShape();
    } else {
      result.format = "BREP";
      BRep_Builder builder;
      if (!BRepTools::Read(result.shape, path.c_str(), builder)) fail(Error_code::parse_error, "not a readable BREP file");
    }
  } catch (const Standard_Failure& e) {
    fail(Error_code::parse_error, std::string("OpenCASCADE could not read it: ") + e.GetMessageString());
  }
  if (result.shape.IsNull()) fail(Error_code::parse_error, "the file holds no shape");
  TopTools_IndexedMapOfShape solids, faces;
  TopExp::MapShapes(result.shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(result.shape, TopAbs_FACE, faces);
  if (solids.Extent() == 0)
    fail(Error_code::parse_error, "the file holds no solid (" + std::to_string(faces.Extent()) +
                                      " faces); a sweep meshes closed solids");
  return result;
}

// Writes `shape` as STEP (AP214) with lengths in `unit` ("MM", "M", "INCH", ...: the shape's
// co-ordinates are taken to be in that unit), or as BREP by the extension; through a
// temporary file renamed onto `path`.
inline void write_cad_file(const TopoDS_Shape& shape, const std::string& path, const std::string& unit = "MM") {
  const std::string ext = internal::file_extension(path);
  const bool step = ext == ".step" || ext == ".stp";
  if (!step && ext != ".brep" && ext != ".brp")
    throw Sweep_error(Error_code::invalid_argument, "'" + path + "': unknown CAD file extension '" + ext + "'");
  std::random_device seed;
  const std::string temp = path + ".tmp" + std::to_string(seed()) + ext;
  const internal::Occ_quiet quiet;
  bool ok = false;
  if (step) {
    const double factor = internal::millimetres_per_unit(unit);
    if (factor == 0) throw Sweep_error(Error_code::invalid_argument, "'" + path + "': unknown length unit '" + unit + "'");
    STEPControl_Writer writer;  // defines the translator's parameters: set them after
    const std::string previous = Interface_Static::CVal("write.step.unit");
    Interface_Static::SetCVal("write.step.unit", unit.c_str());
    // The shape is in `unit` and so is the file: no scaling, whatever a reader set globally.
    writer.Model()->SetLocalLengthUnit(factor);
    writer.Model()->SetWriteLengthUnit(factor);
    ok = writer.Transfer(shape, STEPControl_AsIs) == IFSelect_RetDone && writer.Write(temp.c_str()) == IFSelect_RetDone;
    Interface_Static::SetCVal("write.step.unit", previous.c_str());
  } else {
    ok = BRepTools::Write(shape, temp.c_str());
  }
  std::error_code ec;
  if (ok) std::filesystem::rename(temp, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(temp, ec);
    throw Sweep_error(Error_code::io_error, "cannot write '" + path + "'");
  }
}

} // namespace Sweep_mesher_3

#endif
