/* The traditional name of the PHIGS C binding header (ISO/IEC 9593-4): see <phigs/phigs.h>. */
#include <phigs/phigs.h>
