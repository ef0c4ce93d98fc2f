// Debian 12's expat (2.5.0 with the 2.6 security backports) defers re-parsing of partial
// tokens. VTK 9.2's XML reader relies on expat reporting the <AppendedData> element as soon as
// its bytes are fed, so with deferral every .vtu whose appended data is raw binary — the
// default of vtkXMLWriter and of ParaView's Save Data — fails with "not well-formed (invalid
// token)". This tool's own XML_ParserCreate (found before libexpat's because the executable
// exports it) creates the parser as usual and turns deferral off, which VTK 9.3 does itself.
#include <dlfcn.h>

extern "C"
{
  struct XML_ParserStruct;
  using XML_Parser = XML_ParserStruct*;

  __attribute__((visibility("default"))) XML_Parser XML_ParserCreate(const char* encoding)
  {
    using Create = XML_Parser (*)(const char*);
    using SetDeferral = unsigned char (*)(XML_Parser, unsigned char);
    const auto create = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "XML_ParserCreate"));
    if (!create)
    {
      return nullptr;
    }
    XML_Parser parser = create(encoding);
    // Present in expat >= 2.6 and in Debian's patched 2.5; absent in older ones (no deferral).
    const auto setDeferral = reinterpret_cast<SetDeferral>(dlsym(RTLD_DEFAULT, "XML_SetReparseDeferralEnabled"));
    if (parser && setDeferral)
    {
      setDeferral(parser, 0);
    }
    return parser;
  }
}
