#include "scenario_tables.hpp"

#include "scenario.hpp"

namespace ewhflex {

Scenario::Scenario() : tables_(std::make_unique<ScenarioTables>()) {}
Scenario::Scenario(const Scenario& other)
    : file(other.file),
      sources(other.sources),
      tables_(std::make_unique<ScenarioTables>(*other.tables_)) {}
Scenario& Scenario::operator=(const Scenario& other) {
    if (this != &other) {
        file = other.file;
        sources = other.sources;
        *tables_ = *other.tables_;
    }
    return *this;
}
Scenario::~Scenario() = default;

// Each table is a base of ScenarioTables: the accessors are its conversions.
const RunTable& Scenario::run() const {
    return *tables_;
}
RunTable& Scenario::run() {
    return *tables_;
}
const ThermalTable& Scenario::thermal() const {
    return *tables_;
}
ThermalTable& Scenario::thermal() {
    return *tables_;
}
const DemandTable& Scenario::demand() const {
    return *tables_;
}
DemandTable& Scenario::demand() {
    return *tables_;
}
const RoomTable& Scenario::room() const {
    return *tables_;
}
RoomTable& Scenario::room() {
    return *tables_;
}
const FlexibilityTable& Scenario::flexibility() const {
    return *tables_;
}
FlexibilityTable& Scenario::flexibility() {
    return *tables_;
}
const ActivationTable& Scenario::activation() const {
    return *tables_;
}
ActivationTable& Scenario::activation() {
    return *tables_;
}
const DispatchTable& Scenario::dispatch() const {
    return *tables_;
}
DispatchTable& Scenario::dispatch() {
    return *tables_;
}
const DataTable& Scenario::data() const {
    return *tables_;
}
DataTable& Scenario::data() {
    return *tables_;
}
const WaterConstants& Scenario::water() const {
    return *tables_;
}
WaterConstants& Scenario::water() {
    return *tables_;
}
const ScenarioTables& Scenario::tables() const {
    return *tables_;
}
ScenarioTables& Scenario::tables() {
    return *tables_;
}

}  // namespace ewhflex
