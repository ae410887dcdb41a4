// The fuzz build's tinygltf: the parser compiled from Debian's own header (which holds the
// implementation) with the fuzz build's flags, so that libFuzzer sees its branches and ASan and
// UBSan its reads. Every other build links Debian's prebuilt libtinygltf instead. The image codecs
// stay in Debian's libstb: Untangle never decodes an image.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
