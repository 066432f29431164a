#pragma once

// The error every depthcue XML format (display descriptions, protocols, transfer functions)
// throws for content it does not accept. It carries where (file, line, column and the element
// or attribute: "element <projector> attribute 'xMm'") apart from what is wrong ("required"),
// and prints them as one line:
//
//   file.xml:12:5: element <projector> attribute 'xMm': required

#include "depthcue/core/error.hpp"

namespace depthcue::protocols {

// Malformed or invalid XML content.
class XmlError : public InputError {
public:
  using InputError::InputError;
};

} // namespace depthcue::protocols
