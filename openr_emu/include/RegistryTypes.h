// RegistryTypes.h: the limits, value types and entry kinds of Aperios' registry.
//
// Sony's values. Sony's enumerator NAME_MAX (80, a name's room with its NUL) is
// declared only where <limits.h>'s NAME_MAX macro has not been seen: that macro
// would turn the enumerator into "255 = 80"; after it, NAME_MAX is the host's 255.
// (A <limits.h> read later defines its macro over the enumerator, which is legal.)
#ifndef _RegistryTypes_h_DEFINED
#define _RegistryTypes_h_DEFINED

enum {
    DATA_MAX = 1024,      // the most bytes one value holds
    DISCRIM = '/',        // what separates the parts of an entry's name
    MAXENTRIES_PER_REGISTRY = 10000
};

#ifndef NAME_MAX
enum { NAME_MAX = 80 };
#endif

typedef enum DataType {
    REG_DATATYPE_NONE = 1,
    REG_DATATYPE_INT64 = 2,
    REG_DATATYPE_INT32 = 3,
    REG_DATATYPE_OPAQUE = 4,
    REG_DATATYPE_UNISTRING = 5,
    REG_DATATYPE_FLOAT = 6,
    REG_DATATYPE_CHARSTRING = 7,
    REG_DATATYPE_OID = 8,
    REG_DATATYPE_RID = 9,
    REG_DATATYPE_UNDEF = 10
} RegValueType;

// An entry is an inner node (it has children) or a leaf (it has a value).
typedef enum EntryType {
    NODE = 1,
    LEAF = 2
} RegEntryType;

#endif  // _RegistryTypes_h_DEFINED
