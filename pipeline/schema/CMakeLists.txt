include(SaboModule)
# The whole case-file schema (`pipeline schema`, CaseFile::load): the case-level keys and
# the parameters every stage declares. The one library above the stages.
sabo_module(NAME schema DEPS sabo::case sabo::build_terrain sabo::simulate sabo::analyse)
