// Writing shapes as STEP and IGES files through OpenCASCADE, for the tests (OCCT's writers print their
// statistics to std::cout: silenced while they run). Test code only: OCCT stays out of the library's
// headers.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Writer.hxx>
#include <TopoDS_Shape.hxx>

namespace vcrf::test {

class QuietOcct {
 public:
  QuietOcct() : saved_(Message::DefaultMessenger()->Printers()) { Message::DefaultMessenger()->ChangePrinters().Clear(); }
  ~QuietOcct() { Message::DefaultMessenger()->ChangePrinters() = saved_; }
  QuietOcct(const QuietOcct&) = delete;
  QuietOcct& operator=(const QuietOcct&) = delete;

 private:
  Message_SequenceOfPrinters saved_;
};

/// @throw std::runtime_error if OCCT cannot transfer or write the shape.
inline void write_step(const TopoDS_Shape& shape, const std::filesystem::path& file, const char* unit = "MM") {
  const QuietOcct quiet;
  STEPControl_Controller::Init();  // the writer's model takes its unit when the writer is made
  Interface_Static::SetCVal("write.step.unit", unit);
  STEPControl_Writer writer;
  const IFSelect_ReturnStatus transferred = writer.Transfer(shape, STEPControl_AsIs);
  const IFSelect_ReturnStatus written = writer.Write(file.string().c_str());
  Interface_Static::SetCVal("write.step.unit", "MM");
  if (transferred != IFSelect_RetDone || written != IFSelect_RetDone)
    throw std::runtime_error("OCCT could not write " + file.string());
}

/// Faces as trimmed surfaces (entity 144), the usual IGES form. @throw std::runtime_error on failure.
inline void write_iges(const TopoDS_Shape& shape, const std::filesystem::path& file, const char* unit = "MM") {
  const QuietOcct quiet;
  IGESControl_Controller::Init();
  IGESControl_Writer writer(unit, 0);
  if (!writer.AddShape(shape)) throw std::runtime_error("OCCT could not add the shape for " + file.string());
  writer.ComputeModel();
  if (!writer.Write(file.string().c_str())) throw std::runtime_error("OCCT could not write " + file.string());
}

}  // namespace vcrf::test
