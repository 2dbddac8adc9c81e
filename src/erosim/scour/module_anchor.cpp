// Placeholder so the module library has a source until its first real file lands.
namespace erosim::scour {
int module_anchor() { return 0; }
}  // namespace erosim::scour
