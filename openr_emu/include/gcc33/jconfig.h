/* jconfig.h: the host's libjpeg configuration, as libjpeg 6b's.
 *
 * Robot code of the era linked libjpeg 6b, which had no memory source or
 * destination; programs that needed one wrote their own under the names
 * libjpeg 8 later took (Sony's W3AIBO has its own jpeg_mem_dest, with
 * another signature). The host's libjpeg-turbo keeps the 6b ABI but
 * declares jpeg_mem_dest and jpeg_mem_src in jpeglib.h when
 * MEM_SRCDST_SUPPORTED is set, which such a program then contradicts. This
 * folder sits on the SDK wrappers' include path only, so robot code sees
 * libjpeg as 6b did: without them. (Its calls still link to the host's
 * library; a program's own jpeg_mem_dest takes the name's place.)
 */
#include_next <jconfig.h>
#undef MEM_SRCDST_SUPPORTED
