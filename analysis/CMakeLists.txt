depthcue_add_module(analysis DEPS depthcue::core fmt::fmt Boost::headers)
