depthcue_add_module(results DEPS depthcue::core fmt::fmt)
