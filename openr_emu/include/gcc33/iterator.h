// iterator.h: g++ 3.3's backward header, which made the standard names it
// brings along visible without std::.
#ifndef AIBO_GCC33_ITERATOR_H
#define AIBO_GCC33_ITERATOR_H

#include <iterator>

using std::iterator_traits;
using std::input_iterator_tag;
using std::output_iterator_tag;
using std::forward_iterator_tag;
using std::bidirectional_iterator_tag;
using std::random_access_iterator_tag;
using std::reverse_iterator;
using std::back_insert_iterator;
using std::front_insert_iterator;
using std::insert_iterator;
using std::back_inserter;
using std::front_inserter;
using std::inserter;
using std::istream_iterator;
using std::ostream_iterator;
using std::advance;
using std::distance;

#endif
