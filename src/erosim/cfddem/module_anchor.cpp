// Placeholder so the module library has a source until its first real file lands.
namespace erosim::cfddem {
int module_anchor() { return 0; }
}  // namespace erosim::cfddem
