// meshopt_codecs.cpp: compiles meshoptimizer 0.18's codecs (the sources of Debian's
// meshoptimizer 0.18+dfsg package, fetched by cmake/MeshoptimizerSource.cmake, unmodified)
// into the runtime with every external name renamed: the public functions get a seam_ prefix
// (meshopt_codecs.h) and the internal namespace `meshopt` becomes `seam_meshopt`. The encoders come along
// but nothing calls them; the shared library drops them (--gc-sections) and exports neither.
#define meshopt seam_meshopt
#define meshopt_encodeVertexBuffer seam_meshopt_encodeVertexBuffer
#define meshopt_encodeVertexBufferBound seam_meshopt_encodeVertexBufferBound
#define meshopt_encodeVertexVersion seam_meshopt_encodeVertexVersion
#define meshopt_decodeVertexBuffer seam_meshopt_decodeVertexBuffer
#define meshopt_encodeIndexBuffer seam_meshopt_encodeIndexBuffer
#define meshopt_encodeIndexBufferBound seam_meshopt_encodeIndexBufferBound
#define meshopt_encodeIndexVersion seam_meshopt_encodeIndexVersion
#define meshopt_decodeIndexBuffer seam_meshopt_decodeIndexBuffer
#define meshopt_encodeIndexSequence seam_meshopt_encodeIndexSequence
#define meshopt_encodeIndexSequenceBound seam_meshopt_encodeIndexSequenceBound
#define meshopt_decodeIndexSequence seam_meshopt_decodeIndexSequence

#include "meshopt_codecs.h"

#include "vertexcodec.cpp"  // from SEAMLESS_MESHOPT_SOURCE_DIR
#include "indexcodec.cpp"
