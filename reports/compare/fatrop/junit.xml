<?xml version='1.0' encoding='utf-8'?>
<testsuites tests="2633" failures="13" errors="0" skipped="0">
  <testsuite name="ocp-verify" tests="2633" failures="13" errors="0" skipped="0">
    <properties>
      <property name="revision" value="95709ce924d1" />
      <property name="versions" value="python=3.11.7 numpy=2.4.6 scipy=1.17.1 numba=0.68.1 casadi=3.8.2 cvxpy=1.9.3 clarabel=0.11.1" />
      <property name="machine" value="x86_64 Linux cores=2" />
      <property name="suite" value="default" />
      <property name="seed" value="0" />
      <property name="families" value="(all)" />
      <property name="audited" value="fatrop" />
      <property name="reference" value="ipopt" />
      <property name="config" value="(defaults)" />
      <property name="config_fingerprint" value="70164e28c7800c2a" />
    </properties>
    <testcase classname="paper.fig1" name="consistency[fatrop]" time="0.001998">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="consistency[ipopt]" time="0.003933">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_paper[fatrop]" time="0.001998">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_ipopt[ipopt]" time="0.003933">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="second_order[fatrop]" time="0.001998">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="second_order[ipopt]" time="0.003933">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="reference_agreement[ipopt+fatrop]" time="0.001282">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="best_known[best_known]" time="0.024059">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="consistency[fatrop]" time="0.001775">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="consistency[ipopt]" time="0.007527">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_paper[fatrop]" time="0.001775">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_ipopt[ipopt]" time="0.007527">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="second_order[fatrop]" time="0.001775">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="second_order[ipopt]" time="0.007527">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="reference_agreement[ipopt+fatrop]" time="0.001545">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="best_known[best_known]" time="0.057413">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="consistency[fatrop]" time="0.002631">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="consistency[ipopt]" time="0.004294">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_paper[fatrop]" time="0.002631">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_ipopt[ipopt]" time="0.004294">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="second_order[fatrop]" time="0.002631">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="second_order[ipopt]" time="0.004294">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="reference_agreement[ipopt+fatrop]" time="0.001342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="best_known[best_known]" time="0.058320">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="consistency[fatrop]" time="0.001395">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="consistency[ipopt]" time="0.007529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_paper[fatrop]" time="0.001395">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_ipopt[ipopt]" time="0.007529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="second_order[fatrop]" time="0.001395">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="second_order[ipopt]" time="0.007529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="reference_agreement[ipopt+fatrop]" time="0.001483">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="best_known[best_known]" time="0.002306">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="consistency[fatrop]" time="0.006924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="consistency[ipopt]" time="0.002815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_paper[fatrop]" time="0.006924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_ipopt[ipopt]" time="0.002815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="second_order[fatrop]" time="0.006924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="second_order[ipopt]" time="0.002815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="reference_agreement[ipopt+fatrop]" time="0.001756">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="best_known[best_known]" time="0.001968">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="consistency[fatrop]" time="0.000972">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="consistency[ipopt]" time="0.002113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_paper[fatrop]" time="0.000972">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_ipopt[ipopt]" time="0.002113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="second_order[fatrop]" time="0.000972">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="second_order[ipopt]" time="0.002113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="reference_agreement[ipopt+fatrop]" time="0.001064">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="best_known[best_known]" time="0.001916">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="consistency[fatrop]" time="0.000882">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="consistency[ipopt]" time="0.002149">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_paper[fatrop]" time="0.000882">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_ipopt[ipopt]" time="0.002149">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="second_order[fatrop]" time="0.000882">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="second_order[ipopt]" time="0.002149">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="reference_agreement[ipopt+fatrop]" time="0.000928">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="best_known[best_known]" time="0.001915">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="consistency[fatrop]" time="0.001079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="consistency[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_paper[fatrop]" time="0.001079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_ipopt[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="second_order[fatrop]" time="0.001079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="second_order[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="reference_agreement[ipopt+fatrop]" time="0.000849">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="best_known[best_known]" time="0.001982">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="consistency[fatrop]" time="0.002096">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="consistency[ipopt]" time="0.003154">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_paper[fatrop]" time="0.002096">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_ipopt[ipopt]" time="0.003154">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="second_order[fatrop]" time="0.002096">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="second_order[ipopt]" time="0.003154">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="reference_agreement[ipopt+fatrop]" time="0.001403">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="best_known[best_known]" time="0.002837">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="consistency[fatrop]" time="0.001872">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="consistency[ipopt]" time="0.003432">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_paper[fatrop]" time="0.001872">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_ipopt[ipopt]" time="0.003432">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="second_order[fatrop]" time="0.001872">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="second_order[ipopt]" time="0.003432">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="reference_agreement[ipopt+fatrop]" time="0.001221">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="best_known[best_known]" time="0.011994">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="consistency[fatrop]" time="0.001545">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="consistency[ipopt]" time="0.004098">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_paper[fatrop]" time="0.001545">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_ipopt[ipopt]" time="0.004098">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="second_order[fatrop]" time="0.001545">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="second_order[ipopt]" time="0.004098">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="reference_agreement[ipopt+fatrop]" time="0.001514">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="best_known[best_known]" time="0.021960">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="consistency[fatrop]" time="0.002822">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="consistency[ipopt]" time="0.005281">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_paper[fatrop]" time="0.002822">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_ipopt[ipopt]" time="0.005281">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="second_order[fatrop]" time="0.002822">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="second_order[ipopt]" time="0.005281">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="reference_agreement[ipopt+fatrop]" time="0.001684">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="best_known[best_known]" time="0.048473">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="consistency[fatrop]" time="0.001685">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="consistency[ipopt]" time="0.004688">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_paper[fatrop]" time="0.001685">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_ipopt[ipopt]" time="0.004688">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="second_order[fatrop]" time="0.001685">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="second_order[ipopt]" time="0.004688">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="reference_agreement[ipopt+fatrop]" time="0.001660">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="best_known[best_known]" time="0.098239">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="consistency[fatrop]" time="0.002040">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="consistency[ipopt]" time="0.004500">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_paper[fatrop]" time="0.002040">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_ipopt[ipopt]" time="0.004500">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="second_order[fatrop]" time="0.002040">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="second_order[ipopt]" time="0.004500">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="reference_agreement[ipopt+fatrop]" time="0.001902">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="best_known[best_known]" time="0.216249">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="consistency[fatrop]" time="0.000578">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="consistency[ipopt]" time="0.001833">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_paper[fatrop]" time="0.000578">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_ipopt[ipopt]" time="0.001833">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="second_order[fatrop]" time="0.000578">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="second_order[ipopt]" time="0.001833">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="reference_agreement[ipopt+fatrop]" time="0.000516">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="global_convex[fatrop]" time="0.000578">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="global_convex[ipopt]" time="0.001833">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="best_known[best_known]" time="0.001201">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="consistency[fatrop]" time="0.001527">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="consistency[ipopt]" time="0.002797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_paper[fatrop]" time="0.001527">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_ipopt[ipopt]" time="0.002797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="second_order[fatrop]" time="0.001527">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="second_order[ipopt]" time="0.002797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="reference_agreement[ipopt+fatrop]" time="0.000833">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="global_convex[fatrop]" time="0.001527">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="global_convex[ipopt]" time="0.002797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="best_known[best_known]" time="0.002335">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="consistency[fatrop]" time="0.001711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="consistency[ipopt]" time="0.002242">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_paper[fatrop]" time="0.001711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_ipopt[ipopt]" time="0.002242">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="second_order[fatrop]" time="0.001711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="second_order[ipopt]" time="0.002242">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="reference_agreement[ipopt+fatrop]" time="0.000880">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="global_convex[fatrop]" time="0.001711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="global_convex[ipopt]" time="0.002242">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="best_known[best_known]" time="0.001494">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="consistency[fatrop]" time="0.001192">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="consistency[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_paper[fatrop]" time="0.001192">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_ipopt[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="second_order[fatrop]" time="0.001192">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="second_order[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="reference_agreement[ipopt+fatrop]" time="0.000813">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="global_convex[fatrop]" time="0.001192">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="global_convex[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="best_known[best_known]" time="0.001695">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="consistency[fatrop]" time="0.000865">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="consistency[ipopt]" time="0.002081">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_paper[fatrop]" time="0.000865">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_ipopt[ipopt]" time="0.002081">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="second_order[fatrop]" time="0.000865">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="second_order[ipopt]" time="0.002081">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="reference_agreement[ipopt+fatrop]" time="0.000698">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="global_convex[fatrop]" time="0.000865">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="global_convex[ipopt]" time="0.002081">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="best_known[best_known]" time="0.001682">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="consistency[fatrop]" time="0.001630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="consistency[ipopt]" time="0.002557">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_paper[fatrop]" time="0.001630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_ipopt[ipopt]" time="0.002557">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="second_order[fatrop]" time="0.001630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="second_order[ipopt]" time="0.002557">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="reference_agreement[ipopt+fatrop]" time="0.000945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="global_convex[fatrop]" time="0.001630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="global_convex[ipopt]" time="0.002557">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="best_known[best_known]" time="0.001847">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="consistency[fatrop]" time="0.000843">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="consistency[ipopt]" time="0.001799">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_paper[fatrop]" time="0.000843">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_ipopt[ipopt]" time="0.001799">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="second_order[fatrop]" time="0.000843">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="second_order[ipopt]" time="0.001799">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="reference_agreement[ipopt+fatrop]" time="0.000661">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="global_convex[fatrop]" time="0.000843">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="global_convex[ipopt]" time="0.001799">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="best_known[best_known]" time="0.001495">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="consistency[fatrop]" time="0.002447">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="consistency[ipopt]" time="0.004735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_paper[fatrop]" time="0.002447">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
      <failure message="pg_inf=2.541e-05 (tolerance 1.0e-05)" type="check_failed">pg_inf=2.541e-05 (tolerance 1.0e-05)</failure>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_ipopt[ipopt]" time="0.004735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="second_order[fatrop]" time="0.002447">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="second_order[ipopt]" time="0.004735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
      <failure message="class=1.000e+00 (tolerance 0.0e+00) audited_failed" type="check_failed">class=1.000e+00 (tolerance 0.0e+00) audited_failed</failure>
    </testcase>
    <testcase classname="convex.convex-007" name="reference_agreement[ipopt+fatrop]" time="0.002352">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="global_convex[fatrop]" time="0.002447">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="global_convex[ipopt]" time="0.004735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="best_known[best_known]" time="0.002191">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']" type="check_failed">unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']</failure>
    </testcase>
    <testcase classname="convex.convex-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="consistency[fatrop]" time="0.000878">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="consistency[ipopt]" time="0.001812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_paper[fatrop]" time="0.000878">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_ipopt[ipopt]" time="0.001812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="second_order[fatrop]" time="0.000878">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="second_order[ipopt]" time="0.001812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="reference_agreement[ipopt+fatrop]" time="0.000547">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="global_convex[fatrop]" time="0.000878">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="global_convex[ipopt]" time="0.001812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="best_known[best_known]" time="0.001084">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="consistency[fatrop]" time="0.000883">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="consistency[ipopt]" time="0.002466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_paper[fatrop]" time="0.000883">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_ipopt[ipopt]" time="0.002466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="second_order[fatrop]" time="0.000883">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="second_order[ipopt]" time="0.002466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="reference_agreement[ipopt+fatrop]" time="0.000993">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="global_convex[fatrop]" time="0.000883">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="global_convex[ipopt]" time="0.002466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="best_known[best_known]" time="0.001756">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="consistency[fatrop]" time="0.000600">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="consistency[ipopt]" time="0.002098">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_paper[fatrop]" time="0.000600">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_ipopt[ipopt]" time="0.002098">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="second_order[fatrop]" time="0.000600">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="second_order[ipopt]" time="0.002098">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="reference_agreement[ipopt+fatrop]" time="0.000659">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="global_convex[fatrop]" time="0.000600">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="global_convex[ipopt]" time="0.002098">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="best_known[best_known]" time="0.001654">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="consistency[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="consistency[ipopt]" time="0.002383">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_paper[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_ipopt[ipopt]" time="0.002383">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="second_order[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="second_order[ipopt]" time="0.002383">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="reference_agreement[ipopt+fatrop]" time="0.000936">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="global_convex[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="global_convex[ipopt]" time="0.002383">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="best_known[best_known]" time="0.001561">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="consistency[fatrop]" time="0.000781">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="consistency[ipopt]" time="0.001911">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_paper[fatrop]" time="0.000781">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_ipopt[ipopt]" time="0.001911">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="second_order[fatrop]" time="0.000781">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="second_order[ipopt]" time="0.001911">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="reference_agreement[ipopt+fatrop]" time="0.000841">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="global_convex[fatrop]" time="0.000781">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="global_convex[ipopt]" time="0.001911">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="best_known[best_known]" time="0.001419">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="consistency[fatrop]" time="0.001523">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="consistency[ipopt]" time="0.002575">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_paper[fatrop]" time="0.001523">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_ipopt[ipopt]" time="0.002575">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="second_order[fatrop]" time="0.001523">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="second_order[ipopt]" time="0.002575">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="reference_agreement[ipopt+fatrop]" time="0.000889">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="global_convex[fatrop]" time="0.001523">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="global_convex[ipopt]" time="0.002575">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="best_known[best_known]" time="0.002364">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="consistency[fatrop]" time="0.001488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="consistency[ipopt]" time="0.002643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_paper[fatrop]" time="0.001488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_ipopt[ipopt]" time="0.002643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="second_order[fatrop]" time="0.001488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="second_order[ipopt]" time="0.002643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="reference_agreement[ipopt+fatrop]" time="0.000902">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="global_convex[fatrop]" time="0.001488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="global_convex[ipopt]" time="0.002643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="best_known[best_known]" time="0.001547">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="consistency[fatrop]" time="0.001653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="consistency[ipopt]" time="0.003748">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_paper[fatrop]" time="0.001653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_ipopt[ipopt]" time="0.003748">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="second_order[fatrop]" time="0.001653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="second_order[ipopt]" time="0.003748">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="reference_agreement[ipopt+fatrop]" time="0.001367">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="global_convex[fatrop]" time="0.001653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="global_convex[ipopt]" time="0.003748">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="best_known[best_known]" time="0.003485">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="consistency[fatrop]" time="0.000566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="consistency[ipopt]" time="0.001699">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_paper[fatrop]" time="0.000566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_ipopt[ipopt]" time="0.001699">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="second_order[fatrop]" time="0.000566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="second_order[ipopt]" time="0.001699">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="reference_agreement[ipopt+fatrop]" time="0.000510">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="global_convex[fatrop]" time="0.000566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="global_convex[ipopt]" time="0.001699">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="best_known[best_known]" time="0.001099">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="consistency[fatrop]" time="0.000715">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="consistency[ipopt]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_paper[fatrop]" time="0.000715">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_ipopt[ipopt]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="second_order[fatrop]" time="0.000715">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="second_order[ipopt]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="reference_agreement[ipopt+fatrop]" time="0.000909">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="global_convex[fatrop]" time="0.000715">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="global_convex[ipopt]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="best_known[best_known]" time="0.001463">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="consistency[fatrop]" time="0.000611">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="consistency[ipopt]" time="0.001782">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_paper[fatrop]" time="0.000611">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_ipopt[ipopt]" time="0.001782">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="second_order[fatrop]" time="0.000611">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="second_order[ipopt]" time="0.001782">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="reference_agreement[ipopt+fatrop]" time="0.000580">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="global_convex[fatrop]" time="0.000611">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="global_convex[ipopt]" time="0.001782">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="best_known[best_known]" time="0.001368">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="consistency[fatrop]" time="0.000785">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="consistency[ipopt]" time="0.002337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_paper[fatrop]" time="0.000785">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_ipopt[ipopt]" time="0.002337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="second_order[fatrop]" time="0.000785">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="second_order[ipopt]" time="0.002337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="reference_agreement[ipopt+fatrop]" time="0.000795">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="global_convex[fatrop]" time="0.000785">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="global_convex[ipopt]" time="0.002337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="best_known[best_known]" time="0.002122">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="consistency[fatrop]" time="0.000905">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="consistency[ipopt]" time="0.001907">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_paper[fatrop]" time="0.000905">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_ipopt[ipopt]" time="0.001907">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="second_order[fatrop]" time="0.000905">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="second_order[ipopt]" time="0.001907">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="reference_agreement[ipopt+fatrop]" time="0.000615">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="global_convex[fatrop]" time="0.000905">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="global_convex[ipopt]" time="0.001907">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="best_known[best_known]" time="0.001490">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="consistency[fatrop]" time="0.000982">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="consistency[ipopt]" time="0.002795">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_paper[fatrop]" time="0.000982">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_ipopt[ipopt]" time="0.002795">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="second_order[fatrop]" time="0.000982">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="second_order[ipopt]" time="0.002795">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="reference_agreement[ipopt+fatrop]" time="0.000942">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="global_convex[fatrop]" time="0.000982">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="global_convex[ipopt]" time="0.002795">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="best_known[best_known]" time="0.002160">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="consistency[fatrop]" time="0.001135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="consistency[ipopt]" time="0.002182">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_paper[fatrop]" time="0.001135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_ipopt[ipopt]" time="0.002182">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="second_order[fatrop]" time="0.001135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="second_order[ipopt]" time="0.002182">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="reference_agreement[ipopt+fatrop]" time="0.000778">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="global_convex[fatrop]" time="0.001135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="global_convex[ipopt]" time="0.002182">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="best_known[best_known]" time="0.001630">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="consistency[fatrop]" time="0.002103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="consistency[ipopt]" time="0.004705">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_paper[fatrop]" time="0.002103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_ipopt[ipopt]" time="0.004705">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="second_order[fatrop]" time="0.002103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="second_order[ipopt]" time="0.004705">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="reference_agreement[ipopt+fatrop]" time="0.001939">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="global_convex[fatrop]" time="0.002103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="global_convex[ipopt]" time="0.004705">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="best_known[best_known]" time="0.002183">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="consistency[fatrop]" time="0.001100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="consistency[ipopt]" time="0.004332">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_paper[fatrop]" time="0.001100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_ipopt[ipopt]" time="0.004332">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="second_order[fatrop]" time="0.001100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="second_order[ipopt]" time="0.004332">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="reference_agreement[ipopt+fatrop]" time="0.001140">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="best_known[best_known]" time="0.011282">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="consistency[fatrop]" time="0.001894">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="consistency[ipopt]" time="0.004535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_paper[fatrop]" time="0.001894">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_ipopt[ipopt]" time="0.004535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="second_order[fatrop]" time="0.001894">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="second_order[ipopt]" time="0.004535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="reference_agreement[ipopt+fatrop]" time="0.001499">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="best_known[best_known]" time="0.030399">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="consistency[fatrop]" time="0.001595">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="consistency[ipopt]" time="0.003742">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_paper[fatrop]" time="0.001595">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_ipopt[ipopt]" time="0.003742">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="second_order[fatrop]" time="0.001595">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="second_order[ipopt]" time="0.003742">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="reference_agreement[ipopt+fatrop]" time="0.001586">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="best_known[best_known]" time="0.014297">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="consistency[fatrop]" time="0.002457">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="consistency[ipopt]" time="0.005715">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_paper[fatrop]" time="0.002457">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_ipopt[ipopt]" time="0.005715">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="second_order[fatrop]" time="0.002457">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="second_order[ipopt]" time="0.005715">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="reference_agreement[ipopt+fatrop]" time="0.002106">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="best_known[best_known]" time="0.039925">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="consistency[fatrop]" time="0.001409">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="consistency[ipopt]" time="0.003786">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_paper[fatrop]" time="0.001409">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_ipopt[ipopt]" time="0.003786">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="second_order[fatrop]" time="0.001409">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="second_order[ipopt]" time="0.003786">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="reference_agreement[ipopt+fatrop]" time="0.001275">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="best_known[best_known]" time="0.026029">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="consistency[fatrop]" time="0.001003">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="consistency[ipopt]" time="0.001884">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_paper[fatrop]" time="0.001003">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_ipopt[ipopt]" time="0.001884">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="second_order[fatrop]" time="0.001003">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="second_order[ipopt]" time="0.001884">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="reference_agreement[ipopt+fatrop]" time="0.000720">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="best_known[best_known]" time="0.001601">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="consistency[fatrop]" time="0.001396">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="consistency[ipopt]" time="0.004805">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_paper[fatrop]" time="0.001396">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_ipopt[ipopt]" time="0.004805">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="second_order[fatrop]" time="0.001396">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="second_order[ipopt]" time="0.004805">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="reference_agreement[ipopt+fatrop]" time="0.001502">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="best_known[best_known]" time="0.021255">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="consistency[fatrop]" time="0.001555">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="consistency[ipopt]" time="0.002961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_paper[fatrop]" time="0.001555">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_ipopt[ipopt]" time="0.002961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="second_order[fatrop]" time="0.001555">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="second_order[ipopt]" time="0.002961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="reference_agreement[ipopt+fatrop]" time="0.001156">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="best_known[best_known]" time="0.013823">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="consistency[fatrop]" time="0.001640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="consistency[ipopt]" time="0.003554">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_paper[fatrop]" time="0.001640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_ipopt[ipopt]" time="0.003554">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="second_order[fatrop]" time="0.001640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="second_order[ipopt]" time="0.003554">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="reference_agreement[ipopt+fatrop]" time="0.001224">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="best_known[best_known]" time="0.014522">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="consistency[fatrop]" time="0.000931">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="consistency[ipopt]" time="0.002459">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_paper[fatrop]" time="0.000931">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_ipopt[ipopt]" time="0.002459">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="second_order[fatrop]" time="0.000931">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="second_order[ipopt]" time="0.002459">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="reference_agreement[ipopt+fatrop]" time="0.000932">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="best_known[best_known]" time="0.012937">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="consistency[fatrop]" time="0.001093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="consistency[ipopt]" time="0.002537">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_paper[fatrop]" time="0.001093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_ipopt[ipopt]" time="0.002537">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="second_order[fatrop]" time="0.001093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="second_order[ipopt]" time="0.002537">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="reference_agreement[ipopt+fatrop]" time="0.000845">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="best_known[best_known]" time="0.001881">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="consistency[fatrop]" time="0.001369">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="consistency[ipopt]" time="0.002920">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_paper[fatrop]" time="0.001369">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_ipopt[ipopt]" time="0.002920">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="second_order[fatrop]" time="0.001369">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="second_order[ipopt]" time="0.002920">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="reference_agreement[ipopt+fatrop]" time="0.001071">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="best_known[best_known]" time="0.001925">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="consistency[fatrop]" time="0.000714">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="consistency[ipopt]" time="0.001907">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_paper[fatrop]" time="0.000714">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_ipopt[ipopt]" time="0.001907">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="second_order[fatrop]" time="0.000714">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="second_order[ipopt]" time="0.001907">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="reference_agreement[ipopt+fatrop]" time="0.000682">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="best_known[best_known]" time="0.002004">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="consistency[fatrop]" time="0.001237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="consistency[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_paper[fatrop]" time="0.001237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_ipopt[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="second_order[fatrop]" time="0.001237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="second_order[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="reference_agreement[ipopt+fatrop]" time="0.000918">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="best_known[best_known]" time="0.043317">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="consistency[fatrop]" time="0.001604">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="consistency[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_paper[fatrop]" time="0.001604">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_ipopt[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="second_order[fatrop]" time="0.001604">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="second_order[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="reference_agreement[ipopt+fatrop]" time="0.001357">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="best_known[best_known]" time="0.023992">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="consistency[fatrop]" time="0.000720">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="consistency[ipopt]" time="0.001796">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_paper[fatrop]" time="0.000720">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_ipopt[ipopt]" time="0.001796">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="second_order[fatrop]" time="0.000720">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="second_order[ipopt]" time="0.001796">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="reference_agreement[ipopt+fatrop]" time="0.000946">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="best_known[best_known]" time="0.001622">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="consistency[fatrop]" time="0.001279">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="consistency[ipopt]" time="0.002651">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_paper[fatrop]" time="0.001279">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_ipopt[ipopt]" time="0.002651">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="second_order[fatrop]" time="0.001279">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="second_order[ipopt]" time="0.002651">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="reference_agreement[ipopt+fatrop]" time="0.000966">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="best_known[best_known]" time="0.013220">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="consistency[fatrop]" time="0.001239">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="consistency[ipopt]" time="0.002384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_paper[fatrop]" time="0.001239">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_ipopt[ipopt]" time="0.002384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="second_order[fatrop]" time="0.001239">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="second_order[ipopt]" time="0.002384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="reference_agreement[ipopt+fatrop]" time="0.000892">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="best_known[best_known]" time="0.001718">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="consistency[fatrop]" time="0.001411">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="consistency[ipopt]" time="0.002278">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_paper[fatrop]" time="0.001411">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_ipopt[ipopt]" time="0.002278">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="second_order[fatrop]" time="0.001411">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="second_order[ipopt]" time="0.002278">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="reference_agreement[ipopt+fatrop]" time="0.001049">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="best_known[best_known]" time="0.013250">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="consistency[fatrop]" time="0.002101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="consistency[ipopt]" time="0.003997">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_paper[fatrop]" time="0.002101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_ipopt[ipopt]" time="0.003997">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="second_order[fatrop]" time="0.002101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="second_order[ipopt]" time="0.003997">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="reference_agreement[ipopt+fatrop]" time="0.001503">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="best_known[best_known]" time="0.112403">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="consistency[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="consistency[ipopt]" time="0.002055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_paper[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_ipopt[ipopt]" time="0.002055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="second_order[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="second_order[ipopt]" time="0.002055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="reference_agreement[ipopt+fatrop]" time="0.000727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="best_known[best_known]" time="0.001587">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="consistency[fatrop]" time="0.000694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="consistency[ipopt]" time="0.002001">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_paper[fatrop]" time="0.000694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_ipopt[ipopt]" time="0.002001">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="second_order[fatrop]" time="0.000694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="second_order[ipopt]" time="0.002001">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="reference_agreement[ipopt+fatrop]" time="0.000686">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="best_known[best_known]" time="0.001739">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="consistency[fatrop]" time="0.001569">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="consistency[ipopt]" time="0.005148">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_paper[fatrop]" time="0.001569">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_ipopt[ipopt]" time="0.005148">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="second_order[fatrop]" time="0.001569">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="second_order[ipopt]" time="0.005148">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="reference_agreement[ipopt+fatrop]" time="0.001524">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="best_known[best_known]" time="0.026914">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="consistency[fatrop]" time="0.001299">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="consistency[ipopt]" time="0.002330">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_paper[fatrop]" time="0.001299">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_ipopt[ipopt]" time="0.002330">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="second_order[fatrop]" time="0.001299">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="second_order[ipopt]" time="0.002330">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="reference_agreement[ipopt+fatrop]" time="0.000862">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="best_known[best_known]" time="0.002259">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="consistency[fatrop]" time="0.001628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="consistency[ipopt]" time="0.003594">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_paper[fatrop]" time="0.001628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_ipopt[ipopt]" time="0.003594">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="second_order[fatrop]" time="0.001628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="second_order[ipopt]" time="0.003594">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="reference_agreement[ipopt+fatrop]" time="0.001113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="best_known[best_known]" time="0.011795">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="consistency[fatrop]" time="0.001072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="consistency[ipopt]" time="0.003135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_paper[fatrop]" time="0.001072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_ipopt[ipopt]" time="0.003135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="second_order[fatrop]" time="0.001072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="second_order[ipopt]" time="0.003135">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="reference_agreement[ipopt+fatrop]" time="0.001034">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="best_known[best_known]" time="0.011715">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="consistency[fatrop]" time="0.001714">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="consistency[ipopt]" time="0.002994">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_paper[fatrop]" time="0.001714">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_ipopt[ipopt]" time="0.002994">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="second_order[fatrop]" time="0.001714">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="second_order[ipopt]" time="0.002994">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="reference_agreement[ipopt+fatrop]" time="0.001223">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="best_known[best_known]" time="0.014006">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="consistency[fatrop]" time="0.001343">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="consistency[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_paper[fatrop]" time="0.001343">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_ipopt[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="second_order[fatrop]" time="0.001343">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="second_order[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="reference_agreement[ipopt+fatrop]" time="0.001026">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="best_known[best_known]" time="0.024547">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="consistency[fatrop]" time="0.001778">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="consistency[ipopt]" time="0.002788">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_paper[fatrop]" time="0.001778">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_ipopt[ipopt]" time="0.002788">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="second_order[fatrop]" time="0.001778">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="second_order[ipopt]" time="0.002788">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="reference_agreement[ipopt+fatrop]" time="0.001097">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="best_known[best_known]" time="0.024421">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="consistency[fatrop]" time="0.001101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="consistency[ipopt]" time="0.002049">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_paper[fatrop]" time="0.001101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_ipopt[ipopt]" time="0.002049">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="second_order[fatrop]" time="0.001101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="second_order[ipopt]" time="0.002049">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="reference_agreement[ipopt+fatrop]" time="0.000811">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="best_known[best_known]" time="0.001705">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="consistency[fatrop]" time="0.001217">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="consistency[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_paper[fatrop]" time="0.001217">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_ipopt[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="second_order[fatrop]" time="0.001217">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="second_order[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="reference_agreement[ipopt+fatrop]" time="0.001126">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="best_known[best_known]" time="0.011179">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="consistency[fatrop]" time="0.000924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="consistency[ipopt]" time="0.002888">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_paper[fatrop]" time="0.000924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_ipopt[ipopt]" time="0.002888">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="second_order[fatrop]" time="0.000924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="second_order[ipopt]" time="0.002888">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="reference_agreement[ipopt+fatrop]" time="0.000915">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="best_known[best_known]" time="0.013279">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="consistency[fatrop]" time="0.001787">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="consistency[ipopt]" time="0.003205">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_paper[fatrop]" time="0.001787">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_ipopt[ipopt]" time="0.003205">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="second_order[fatrop]" time="0.001787">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="second_order[ipopt]" time="0.003205">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="reference_agreement[ipopt+fatrop]" time="0.001385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="best_known[best_known]" time="0.013666">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="consistency[fatrop]" time="0.001389">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="consistency[ipopt]" time="0.002548">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_paper[fatrop]" time="0.001389">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_ipopt[ipopt]" time="0.002548">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="second_order[fatrop]" time="0.001389">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="second_order[ipopt]" time="0.002548">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="reference_agreement[ipopt+fatrop]" time="0.001137">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="best_known[best_known]" time="0.012951">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="consistency[fatrop]" time="0.000733">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="consistency[ipopt]" time="0.002277">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_paper[fatrop]" time="0.000733">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_ipopt[ipopt]" time="0.002277">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="second_order[fatrop]" time="0.000733">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="second_order[ipopt]" time="0.002277">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="reference_agreement[ipopt+fatrop]" time="0.000728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="best_known[best_known]" time="0.001526">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="consistency[fatrop]" time="0.001496">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="consistency[ipopt]" time="0.003180">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_paper[fatrop]" time="0.001496">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_ipopt[ipopt]" time="0.003180">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="second_order[fatrop]" time="0.001496">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="second_order[ipopt]" time="0.003180">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="reference_agreement[ipopt+fatrop]" time="0.001294">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="best_known[best_known]" time="0.002020">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="consistency[fatrop]" time="0.001228">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="consistency[ipopt]" time="0.002424">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_paper[fatrop]" time="0.001228">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_ipopt[ipopt]" time="0.002424">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="second_order[fatrop]" time="0.001228">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="second_order[ipopt]" time="0.002424">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="reference_agreement[ipopt+fatrop]" time="0.000808">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="best_known[best_known]" time="0.001829">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="consistency[fatrop]" time="0.001149">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="consistency[ipopt]" time="0.003027">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_paper[fatrop]" time="0.001149">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_ipopt[ipopt]" time="0.003027">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="second_order[fatrop]" time="0.001149">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="second_order[ipopt]" time="0.003027">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="reference_agreement[ipopt+fatrop]" time="0.001045">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="best_known[best_known]" time="0.047149">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="consistency[fatrop]" time="0.001251">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="consistency[ipopt]" time="0.002344">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_paper[fatrop]" time="0.001251">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_ipopt[ipopt]" time="0.002344">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="second_order[fatrop]" time="0.001251">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="second_order[ipopt]" time="0.002344">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="reference_agreement[ipopt+fatrop]" time="0.000967">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="best_known[best_known]" time="0.022498">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="consistency[fatrop]" time="0.001004">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="consistency[ipopt]" time="0.002217">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_paper[fatrop]" time="0.001004">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_ipopt[ipopt]" time="0.002217">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="second_order[fatrop]" time="0.001004">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="second_order[ipopt]" time="0.002217">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="reference_agreement[ipopt+fatrop]" time="0.000737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="best_known[best_known]" time="0.001726">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="consistency[fatrop]" time="0.001318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="consistency[ipopt]" time="0.002655">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_paper[fatrop]" time="0.001318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_ipopt[ipopt]" time="0.002655">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="second_order[fatrop]" time="0.001318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="second_order[ipopt]" time="0.002655">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="reference_agreement[ipopt+fatrop]" time="0.000915">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="best_known[best_known]" time="0.012946">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="consistency[fatrop]" time="0.000899">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="consistency[ipopt]" time="0.002265">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_paper[fatrop]" time="0.000899">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_ipopt[ipopt]" time="0.002265">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="second_order[fatrop]" time="0.000899">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="second_order[ipopt]" time="0.002265">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="reference_agreement[ipopt+fatrop]" time="0.000955">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="best_known[best_known]" time="0.001856">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="consistency[fatrop]" time="0.001013">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="consistency[ipopt]" time="0.002815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_paper[fatrop]" time="0.001013">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_ipopt[ipopt]" time="0.002815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="second_order[fatrop]" time="0.001013">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="second_order[ipopt]" time="0.002815">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="reference_agreement[ipopt+fatrop]" time="0.001171">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="best_known[best_known]" time="0.012667">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="consistency[fatrop]" time="0.001272">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="consistency[ipopt]" time="0.002776">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_paper[fatrop]" time="0.001272">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_ipopt[ipopt]" time="0.002776">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="second_order[fatrop]" time="0.001272">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="second_order[ipopt]" time="0.002776">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="reference_agreement[ipopt+fatrop]" time="0.001238">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="best_known[best_known]" time="0.097448">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="consistency[fatrop]" time="0.001101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="consistency[ipopt]" time="0.002281">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_paper[fatrop]" time="0.001101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_ipopt[ipopt]" time="0.002281">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="second_order[fatrop]" time="0.001101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="second_order[ipopt]" time="0.002281">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="reference_agreement[ipopt+fatrop]" time="0.000735">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="best_known[best_known]" time="0.001878">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="consistency[fatrop]" time="0.001053">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="consistency[ipopt]" time="0.002437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_paper[fatrop]" time="0.001053">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_ipopt[ipopt]" time="0.002437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="second_order[fatrop]" time="0.001053">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="second_order[ipopt]" time="0.002437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="reference_agreement[ipopt+fatrop]" time="0.000837">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="best_known[best_known]" time="0.002273">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="consistency[fatrop]" time="0.001810">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="consistency[ipopt]" time="0.005090">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_paper[fatrop]" time="0.001810">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_ipopt[ipopt]" time="0.005090">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="second_order[fatrop]" time="0.001810">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="second_order[ipopt]" time="0.005090">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="reference_agreement[ipopt+fatrop]" time="0.001858">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="best_known[best_known]" time="0.022786">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="consistency[fatrop]" time="0.001242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="consistency[ipopt]" time="0.002062">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_paper[fatrop]" time="0.001242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_ipopt[ipopt]" time="0.002062">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="second_order[fatrop]" time="0.001242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="second_order[ipopt]" time="0.002062">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="reference_agreement[ipopt+fatrop]" time="0.000915">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="best_known[best_known]" time="0.002093">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="consistency[fatrop]" time="0.001061">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="consistency[ipopt]" time="0.002150">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_paper[fatrop]" time="0.001061">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_ipopt[ipopt]" time="0.002150">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="second_order[fatrop]" time="0.001061">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="second_order[ipopt]" time="0.002150">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="reference_agreement[ipopt+fatrop]" time="0.000719">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="best_known[best_known]" time="0.002086">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="consistency[fatrop]" time="0.000812">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="consistency[ipopt]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_paper[fatrop]" time="0.000812">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_ipopt[ipopt]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="second_order[fatrop]" time="0.000812">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="second_order[ipopt]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="reference_agreement[ipopt+fatrop]" time="0.000833">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="best_known[best_known]" time="0.002104">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="consistency[fatrop]" time="0.001656">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="consistency[ipopt]" time="0.004079">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_paper[fatrop]" time="0.001656">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_ipopt[ipopt]" time="0.004079">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="second_order[fatrop]" time="0.001656">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="second_order[ipopt]" time="0.004079">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="reference_agreement[ipopt+fatrop]" time="0.001234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="best_known[best_known]" time="0.026928">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="consistency[fatrop]" time="0.001619">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="consistency[ipopt]" time="0.003154">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_paper[fatrop]" time="0.001619">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_ipopt[ipopt]" time="0.003154">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="second_order[fatrop]" time="0.001619">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="second_order[ipopt]" time="0.003154">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="reference_agreement[ipopt+fatrop]" time="0.001403">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="best_known[best_known]" time="0.030403">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="consistency[fatrop]" time="0.002010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="consistency[ipopt]" time="0.003755">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_paper[fatrop]" time="0.002010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_ipopt[ipopt]" time="0.003755">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="second_order[fatrop]" time="0.002010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="second_order[ipopt]" time="0.003755">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="reference_agreement[ipopt+fatrop]" time="0.001654">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="best_known[best_known]" time="0.014552">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="consistency[fatrop]" time="0.000968">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="consistency[ipopt]" time="0.002286">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_paper[fatrop]" time="0.000968">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_ipopt[ipopt]" time="0.002286">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="second_order[fatrop]" time="0.000968">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="second_order[ipopt]" time="0.002286">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="reference_agreement[ipopt+fatrop]" time="0.000843">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="best_known[best_known]" time="0.001741">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="consistency[fatrop]" time="0.000742">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="consistency[ipopt]" time="0.002079">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_paper[fatrop]" time="0.000742">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_ipopt[ipopt]" time="0.002079">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="second_order[fatrop]" time="0.000742">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="second_order[ipopt]" time="0.002079">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="reference_agreement[ipopt+fatrop]" time="0.000745">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="best_known[best_known]" time="0.001822">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="consistency[fatrop]" time="0.001769">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="consistency[ipopt]" time="0.005611">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_paper[fatrop]" time="0.001769">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_ipopt[ipopt]" time="0.005611">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="second_order[fatrop]" time="0.001769">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="second_order[ipopt]" time="0.005611">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="reference_agreement[ipopt+fatrop]" time="0.001774">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="best_known[best_known]" time="0.053697">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="consistency[fatrop]" time="0.001735">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="consistency[ipopt]" time="0.004065">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_paper[fatrop]" time="0.001735">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_ipopt[ipopt]" time="0.004065">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="second_order[fatrop]" time="0.001735">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="second_order[ipopt]" time="0.004065">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="reference_agreement[ipopt+fatrop]" time="0.001342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="best_known[best_known]" time="0.015482">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="consistency[fatrop]" time="0.001630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="consistency[ipopt]" time="0.003652">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_paper[fatrop]" time="0.001630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_ipopt[ipopt]" time="0.003652">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="second_order[fatrop]" time="0.001630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="second_order[ipopt]" time="0.003652">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="reference_agreement[ipopt+fatrop]" time="0.001308">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="best_known[best_known]" time="0.014320">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="consistency[fatrop]" time="0.001481">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="consistency[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_paper[fatrop]" time="0.001481">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_ipopt[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="second_order[fatrop]" time="0.001481">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="second_order[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="reference_agreement[ipopt+fatrop]" time="0.001213">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="best_known[best_known]" time="0.012197">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="consistency[fatrop]" time="0.001357">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="consistency[ipopt]" time="0.003142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_paper[fatrop]" time="0.001357">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_ipopt[ipopt]" time="0.003142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="second_order[fatrop]" time="0.001357">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="second_order[ipopt]" time="0.003142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="reference_agreement[ipopt+fatrop]" time="0.001061">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="best_known[best_known]" time="0.001904">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="consistency[fatrop]" time="0.001487">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="consistency[ipopt]" time="0.002470">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_paper[fatrop]" time="0.001487">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_ipopt[ipopt]" time="0.002470">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="second_order[fatrop]" time="0.001487">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="second_order[ipopt]" time="0.002470">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="reference_agreement[ipopt+fatrop]" time="0.000943">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="best_known[best_known]" time="0.002079">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="consistency[fatrop]" time="0.001266">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="consistency[ipopt]" time="0.003192">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_paper[fatrop]" time="0.001266">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_ipopt[ipopt]" time="0.003192">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="second_order[fatrop]" time="0.001266">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="second_order[ipopt]" time="0.003192">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="reference_agreement[ipopt+fatrop]" time="0.001239">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="best_known[best_known]" time="0.025793">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="consistency[fatrop]" time="0.001492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="consistency[ipopt]" time="0.002547">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_paper[fatrop]" time="0.001492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_ipopt[ipopt]" time="0.002547">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="second_order[fatrop]" time="0.001492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="second_order[ipopt]" time="0.002547">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="reference_agreement[ipopt+fatrop]" time="0.000957">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="best_known[best_known]" time="0.002640">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="consistency[fatrop]" time="0.000921">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="consistency[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_paper[fatrop]" time="0.000921">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_ipopt[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="second_order[fatrop]" time="0.000921">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="second_order[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="reference_agreement[ipopt+fatrop]" time="0.000932">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="best_known[best_known]" time="0.001749">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="consistency[fatrop]" time="0.001387">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="consistency[ipopt]" time="0.003324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_paper[fatrop]" time="0.001387">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_ipopt[ipopt]" time="0.003324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="second_order[fatrop]" time="0.001387">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="second_order[ipopt]" time="0.003324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="reference_agreement[ipopt+fatrop]" time="0.001105">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="best_known[best_known]" time="0.013533">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="consistency[fatrop]" time="0.001246">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="consistency[ipopt]" time="0.002931">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_paper[fatrop]" time="0.001246">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_ipopt[ipopt]" time="0.002931">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="second_order[fatrop]" time="0.001246">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="second_order[ipopt]" time="0.002931">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="reference_agreement[ipopt+fatrop]" time="0.001237">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="best_known[best_known]" time="0.002057">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="consistency[fatrop]" time="0.001410">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="consistency[ipopt]" time="0.003058">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_paper[fatrop]" time="0.001410">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_ipopt[ipopt]" time="0.003058">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="second_order[fatrop]" time="0.001410">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="second_order[ipopt]" time="0.003058">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="reference_agreement[ipopt+fatrop]" time="0.001100">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="best_known[best_known]" time="0.002122">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="consistency[fatrop]" time="0.001494">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="consistency[ipopt]" time="0.003031">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_paper[fatrop]" time="0.001494">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_ipopt[ipopt]" time="0.003031">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="second_order[fatrop]" time="0.001494">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="second_order[ipopt]" time="0.003031">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="reference_agreement[ipopt+fatrop]" time="0.001414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="best_known[best_known]" time="0.026044">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="consistency[fatrop]" time="0.001519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="consistency[ipopt]" time="0.002207">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_paper[fatrop]" time="0.001519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_ipopt[ipopt]" time="0.002207">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="second_order[fatrop]" time="0.001519">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="second_order[ipopt]" time="0.002207">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="reference_agreement[ipopt+fatrop]" time="0.000800">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="best_known[best_known]" time="0.001858">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="consistency[fatrop]" time="0.000801">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="consistency[ipopt]" time="0.002287">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_paper[fatrop]" time="0.000801">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_ipopt[ipopt]" time="0.002287">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="second_order[fatrop]" time="0.000801">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="second_order[ipopt]" time="0.002287">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="reference_agreement[ipopt+fatrop]" time="0.000787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="best_known[best_known]" time="0.002193">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="consistency[fatrop]" time="0.001386">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="consistency[ipopt]" time="0.004063">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_paper[fatrop]" time="0.001386">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_ipopt[ipopt]" time="0.004063">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="second_order[fatrop]" time="0.001386">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="second_order[ipopt]" time="0.004063">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="reference_agreement[ipopt+fatrop]" time="0.001460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="best_known[best_known]" time="0.014997">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="consistency[fatrop]" time="0.001472">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="consistency[ipopt]" time="0.003316">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_paper[fatrop]" time="0.001472">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_ipopt[ipopt]" time="0.003316">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="second_order[fatrop]" time="0.001472">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="second_order[ipopt]" time="0.003316">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="reference_agreement[ipopt+fatrop]" time="0.001268">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="best_known[best_known]" time="0.014599">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="consistency[fatrop]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="consistency[ipopt]" time="0.002305">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_paper[fatrop]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_ipopt[ipopt]" time="0.002305">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="second_order[fatrop]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="second_order[ipopt]" time="0.002305">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="reference_agreement[ipopt+fatrop]" time="0.000795">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="global_convex[fatrop]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="global_convex[ipopt]" time="0.002305">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="best_known[best_known]" time="0.001908">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="consistency[fatrop]" time="0.001409">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="consistency[ipopt]" time="0.003192">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_paper[fatrop]" time="0.001409">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_ipopt[ipopt]" time="0.003192">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="second_order[fatrop]" time="0.001409">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="second_order[ipopt]" time="0.003192">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="reference_agreement[ipopt+fatrop]" time="0.001013">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="best_known[best_known]" time="0.002150">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="consistency[fatrop]" time="0.001270">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="consistency[ipopt]" time="0.002590">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_paper[fatrop]" time="0.001270">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
      <failure message="pg_inf=1.435e-05 (tolerance 1.0e-05)" type="check_failed">pg_inf=1.435e-05 (tolerance 1.0e-05)</failure>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_ipopt[ipopt]" time="0.002590">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="second_order[fatrop]" time="0.001270">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="second_order[ipopt]" time="0.002590">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
      <failure message="class=1.000e+00 (tolerance 0.0e+00) audited_failed" type="check_failed">class=1.000e+00 (tolerance 0.0e+00) audited_failed</failure>
    </testcase>
    <testcase classname="double_integrator.di-002" name="reference_agreement[ipopt+fatrop]" time="0.001158">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="best_known[best_known]" time="0.001719">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']" type="check_failed">unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']</failure>
    </testcase>
    <testcase classname="double_integrator.di-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="consistency[fatrop]" time="0.001987">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="consistency[ipopt]" time="0.003751">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_paper[fatrop]" time="0.001987">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_ipopt[ipopt]" time="0.003751">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="second_order[fatrop]" time="0.001987">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="second_order[ipopt]" time="0.003751">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="reference_agreement[ipopt+fatrop]" time="0.001409">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="best_known[best_known]" time="0.024561">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="consistency[fatrop]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="consistency[ipopt]" time="0.002237">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_paper[fatrop]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_ipopt[ipopt]" time="0.002237">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="second_order[fatrop]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="second_order[ipopt]" time="0.002237">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="reference_agreement[ipopt+fatrop]" time="0.000954">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="best_known[best_known]" time="0.001578">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="consistency[fatrop]" time="0.001582">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="consistency[ipopt]" time="0.003498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_paper[fatrop]" time="0.001582">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_ipopt[ipopt]" time="0.003498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="second_order[fatrop]" time="0.001582">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="second_order[ipopt]" time="0.003498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="reference_agreement[ipopt+fatrop]" time="0.001278">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="best_known[best_known]" time="0.019381">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="consistency[fatrop]" time="0.000909">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="consistency[ipopt]" time="0.002771">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_paper[fatrop]" time="0.000909">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_ipopt[ipopt]" time="0.002771">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="second_order[fatrop]" time="0.000909">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="second_order[ipopt]" time="0.002771">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="reference_agreement[ipopt+fatrop]" time="0.001011">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="best_known[best_known]" time="0.018357">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="consistency[fatrop]" time="0.001561">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="consistency[ipopt]" time="0.003337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_paper[fatrop]" time="0.001561">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_ipopt[ipopt]" time="0.003337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="second_order[fatrop]" time="0.001561">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="second_order[ipopt]" time="0.003337">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="reference_agreement[ipopt+fatrop]" time="0.001271">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="best_known[best_known]" time="0.001846">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="consistency[fatrop]" time="0.001203">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="consistency[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_paper[fatrop]" time="0.001203">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_ipopt[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="second_order[fatrop]" time="0.001203">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="second_order[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="reference_agreement[ipopt+fatrop]" time="0.000887">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="global_convex[fatrop]" time="0.001203">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="global_convex[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="best_known[best_known]" time="0.001897">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="consistency[fatrop]" time="0.001258">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="consistency[ipopt]" time="0.002695">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_paper[fatrop]" time="0.001258">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_ipopt[ipopt]" time="0.002695">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="second_order[fatrop]" time="0.001258">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="second_order[ipopt]" time="0.002695">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="reference_agreement[ipopt+fatrop]" time="0.000869">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="best_known[best_known]" time="0.001437">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="consistency[fatrop]" time="0.001451">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="consistency[ipopt]" time="0.002622">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_paper[fatrop]" time="0.001451">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_ipopt[ipopt]" time="0.002622">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="second_order[fatrop]" time="0.001451">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="second_order[ipopt]" time="0.002622">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="reference_agreement[ipopt+fatrop]" time="0.000913">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="best_known[best_known]" time="0.002194">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="consistency[fatrop]" time="0.003199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="consistency[ipopt]" time="0.003234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_paper[fatrop]" time="0.003199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_ipopt[ipopt]" time="0.003234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="second_order[fatrop]" time="0.003199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="second_order[ipopt]" time="0.003234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="reference_agreement[ipopt+fatrop]" time="0.001059">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="best_known[best_known]" time="0.013132">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="consistency[fatrop]" time="0.000711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="consistency[ipopt]" time="0.003191">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_paper[fatrop]" time="0.000711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_ipopt[ipopt]" time="0.003191">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="second_order[fatrop]" time="0.000711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="second_order[ipopt]" time="0.003191">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="reference_agreement[ipopt+fatrop]" time="0.000689">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="global_convex[fatrop]" time="0.000711">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="global_convex[ipopt]" time="0.003191">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="best_known[best_known]" time="0.001808">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="consistency[fatrop]" time="0.001186">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="consistency[ipopt]" time="0.002427">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_paper[fatrop]" time="0.001186">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_ipopt[ipopt]" time="0.002427">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="second_order[fatrop]" time="0.001186">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="second_order[ipopt]" time="0.002427">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="reference_agreement[ipopt+fatrop]" time="0.000923">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="best_known[best_known]" time="0.001907">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="consistency[fatrop]" time="0.000857">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="consistency[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_paper[fatrop]" time="0.000857">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_ipopt[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="second_order[fatrop]" time="0.000857">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="second_order[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="reference_agreement[ipopt+fatrop]" time="0.000830">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="best_known[best_known]" time="0.001619">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="consistency[fatrop]" time="0.000906">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="consistency[ipopt]" time="0.002551">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_paper[fatrop]" time="0.000906">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_ipopt[ipopt]" time="0.002551">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="second_order[fatrop]" time="0.000906">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="second_order[ipopt]" time="0.002551">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="reference_agreement[ipopt+fatrop]" time="0.001123">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="best_known[best_known]" time="0.013239">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="consistency[fatrop]" time="0.001145">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="consistency[ipopt]" time="0.002391">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_paper[fatrop]" time="0.001145">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_ipopt[ipopt]" time="0.002391">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="second_order[fatrop]" time="0.001145">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="second_order[ipopt]" time="0.002391">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="reference_agreement[ipopt+fatrop]" time="0.000877">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="best_known[best_known]" time="0.001948">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="consistency[fatrop]" time="0.001687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="consistency[ipopt]" time="0.008567">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_paper[fatrop]" time="0.001687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
      <failure message="pg_inf=1.114e-05 (tolerance 1.0e-05)" type="check_failed">pg_inf=1.114e-05 (tolerance 1.0e-05)</failure>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_ipopt[ipopt]" time="0.008567">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="second_order[fatrop]" time="0.001687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="second_order[ipopt]" time="0.008567">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
      <failure message="class=1.000e+00 (tolerance 0.0e+00) audited_failed" type="check_failed">class=1.000e+00 (tolerance 0.0e+00) audited_failed</failure>
    </testcase>
    <testcase classname="double_integrator.di-017" name="reference_agreement[ipopt+fatrop]" time="0.006299">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="best_known[best_known]" time="0.024183">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']" type="check_failed">unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']</failure>
    </testcase>
    <testcase classname="double_integrator.di-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="consistency[fatrop]" time="0.001484">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="consistency[ipopt]" time="0.002609">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_paper[fatrop]" time="0.001484">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_ipopt[ipopt]" time="0.002609">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="second_order[fatrop]" time="0.001484">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="second_order[ipopt]" time="0.002609">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="reference_agreement[ipopt+fatrop]" time="0.000833">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="best_known[best_known]" time="0.001768">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="consistency[fatrop]" time="0.001383">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="consistency[ipopt]" time="0.003442">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_paper[fatrop]" time="0.001383">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_ipopt[ipopt]" time="0.003442">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="second_order[fatrop]" time="0.001383">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="second_order[ipopt]" time="0.003442">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="reference_agreement[ipopt+fatrop]" time="0.001357">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="best_known[best_known]" time="0.014769">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="consistency[fatrop]" time="0.001046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="consistency[ipopt]" time="0.002015">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_paper[fatrop]" time="0.001046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_ipopt[ipopt]" time="0.002015">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="second_order[fatrop]" time="0.001046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="second_order[ipopt]" time="0.002015">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="reference_agreement[ipopt+fatrop]" time="0.000657">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="best_known[best_known]" time="0.001552">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="consistency[fatrop]" time="0.001492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="consistency[ipopt]" time="0.003556">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_paper[fatrop]" time="0.001492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_ipopt[ipopt]" time="0.003556">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="second_order[fatrop]" time="0.001492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="second_order[ipopt]" time="0.003556">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="reference_agreement[ipopt+fatrop]" time="0.001331">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="best_known[best_known]" time="0.002502">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="consistency[fatrop]" time="0.001364">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="consistency[ipopt]" time="0.003252">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_paper[fatrop]" time="0.001364">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_ipopt[ipopt]" time="0.003252">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="second_order[fatrop]" time="0.001364">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="second_order[ipopt]" time="0.003252">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="reference_agreement[ipopt+fatrop]" time="0.001074">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="best_known[best_known]" time="0.001842">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="consistency[fatrop]" time="0.001380">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="consistency[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_paper[fatrop]" time="0.001380">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_ipopt[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="second_order[fatrop]" time="0.001380">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="second_order[ipopt]" time="0.002583">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="reference_agreement[ipopt+fatrop]" time="0.001147">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="best_known[best_known]" time="0.002216">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="consistency[fatrop]" time="0.001674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="consistency[ipopt]" time="0.002938">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_paper[fatrop]" time="0.001674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_ipopt[ipopt]" time="0.002938">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="second_order[fatrop]" time="0.001674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="second_order[ipopt]" time="0.002938">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="reference_agreement[ipopt+fatrop]" time="0.001053">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="best_known[best_known]" time="0.001894">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="consistency[fatrop]" time="0.002060">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="consistency[ipopt]" time="0.003335">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_paper[fatrop]" time="0.002060">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_ipopt[ipopt]" time="0.003335">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="second_order[fatrop]" time="0.002060">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="second_order[ipopt]" time="0.003335">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="reference_agreement[ipopt+fatrop]" time="0.001304">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="best_known[best_known]" time="0.002748">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="consistency[fatrop]" time="0.001079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="consistency[ipopt]" time="0.001826">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_paper[fatrop]" time="0.001079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_ipopt[ipopt]" time="0.001826">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="second_order[fatrop]" time="0.001079">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="second_order[ipopt]" time="0.001826">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="reference_agreement[ipopt+fatrop]" time="0.000672">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="best_known[best_known]" time="0.002043">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="consistency[fatrop]" time="0.002278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="consistency[ipopt]" time="0.004274">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_paper[fatrop]" time="0.002278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_ipopt[ipopt]" time="0.004274">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="second_order[fatrop]" time="0.002278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="second_order[ipopt]" time="0.004274">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="reference_agreement[ipopt+fatrop]" time="0.001941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="best_known[best_known]" time="0.002670">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="consistency[fatrop]" time="0.000786">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="consistency[ipopt]" time="0.002282">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_paper[fatrop]" time="0.000786">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_ipopt[ipopt]" time="0.002282">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="second_order[fatrop]" time="0.000786">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="second_order[ipopt]" time="0.002282">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="reference_agreement[ipopt+fatrop]" time="0.000797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="best_known[best_known]" time="0.002007">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="consistency[fatrop]" time="0.001618">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="consistency[ipopt]" time="0.003273">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_paper[fatrop]" time="0.001618">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_ipopt[ipopt]" time="0.003273">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="second_order[fatrop]" time="0.001618">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="second_order[ipopt]" time="0.003273">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="reference_agreement[ipopt+fatrop]" time="0.001163">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="best_known[best_known]" time="0.002030">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="consistency[fatrop]" time="0.001416">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="consistency[ipopt]" time="0.002783">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_paper[fatrop]" time="0.001416">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_ipopt[ipopt]" time="0.002783">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="second_order[fatrop]" time="0.001416">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="second_order[ipopt]" time="0.002783">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="reference_agreement[ipopt+fatrop]" time="0.001048">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="best_known[best_known]" time="0.002095">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="consistency[fatrop]" time="0.001735">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="consistency[ipopt]" time="0.002953">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_paper[fatrop]" time="0.001735">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_ipopt[ipopt]" time="0.002953">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="second_order[fatrop]" time="0.001735">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="second_order[ipopt]" time="0.002953">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="reference_agreement[ipopt+fatrop]" time="0.001192">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="best_known[best_known]" time="0.002690">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="consistency[fatrop]" time="0.000978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="consistency[ipopt]" time="0.003193">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_paper[fatrop]" time="0.000978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_ipopt[ipopt]" time="0.003193">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="second_order[fatrop]" time="0.000978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="second_order[ipopt]" time="0.003193">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="reference_agreement[ipopt+fatrop]" time="0.000958">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="best_known[best_known]" time="0.010973">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="consistency[fatrop]" time="0.001716">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="consistency[ipopt]" time="0.002768">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_paper[fatrop]" time="0.001716">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_ipopt[ipopt]" time="0.002768">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="second_order[fatrop]" time="0.001716">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="second_order[ipopt]" time="0.002768">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="reference_agreement[ipopt+fatrop]" time="0.001106">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="best_known[best_known]" time="0.002297">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="consistency[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="consistency[ipopt]" time="0.002291">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_paper[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_ipopt[ipopt]" time="0.002291">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="second_order[fatrop]" time="0.001142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="second_order[ipopt]" time="0.002291">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="reference_agreement[ipopt+fatrop]" time="0.000988">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="best_known[best_known]" time="0.001824">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="consistency[fatrop]" time="0.001278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="consistency[ipopt]" time="0.002951">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_paper[fatrop]" time="0.001278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_ipopt[ipopt]" time="0.002951">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="second_order[fatrop]" time="0.001278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="second_order[ipopt]" time="0.002951">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="reference_agreement[ipopt+fatrop]" time="0.001310">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="best_known[best_known]" time="0.002398">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="consistency[fatrop]" time="0.000852">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="consistency[ipopt]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_paper[fatrop]" time="0.000852">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_ipopt[ipopt]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="second_order[fatrop]" time="0.000852">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="second_order[ipopt]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="reference_agreement[ipopt+fatrop]" time="0.000900">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="best_known[best_known]" time="0.002196">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="consistency[fatrop]" time="0.001977">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="consistency[ipopt]" time="0.003941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_paper[fatrop]" time="0.001977">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_ipopt[ipopt]" time="0.003941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="second_order[fatrop]" time="0.001977">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="second_order[ipopt]" time="0.003941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="reference_agreement[ipopt+fatrop]" time="0.001707">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="best_known[best_known]" time="0.002323">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="consistency[fatrop]" time="0.000961">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="consistency[ipopt]" time="0.003365">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_paper[fatrop]" time="0.000961">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_ipopt[ipopt]" time="0.003365">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="second_order[fatrop]" time="0.000961">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="second_order[ipopt]" time="0.003365">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="reference_agreement[ipopt+fatrop]" time="0.000985">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="best_known[best_known]" time="0.013138">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="consistency[fatrop]" time="0.001832">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="consistency[ipopt]" time="0.003158">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_paper[fatrop]" time="0.001832">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_ipopt[ipopt]" time="0.003158">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="second_order[fatrop]" time="0.001832">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="second_order[ipopt]" time="0.003158">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="reference_agreement[ipopt+fatrop]" time="0.001210">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="best_known[best_known]" time="0.002421">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="consistency[fatrop]" time="0.007199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="consistency[ipopt]" time="0.013597">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_paper[fatrop]" time="0.007199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_ipopt[ipopt]" time="0.013597">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="second_order[fatrop]" time="0.007199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="second_order[ipopt]" time="0.013597">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="reference_agreement[ipopt+fatrop]" time="0.006485">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="best_known[best_known]" time="0.528638">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="consistency[fatrop]" time="0.005749">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="consistency[ipopt]" time="0.006787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_paper[fatrop]" time="0.005749">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_ipopt[ipopt]" time="0.006787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="second_order[fatrop]" time="0.005749">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="second_order[ipopt]" time="0.006787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="reference_agreement[ipopt+fatrop]" time="0.009985">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="best_known[best_known]" time="0.066490">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="consistency[fatrop]" time="0.005078">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="consistency[ipopt]" time="0.005898">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_paper[fatrop]" time="0.005078">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_ipopt[ipopt]" time="0.005898">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="second_order[fatrop]" time="0.005078">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="second_order[ipopt]" time="0.005898">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="reference_agreement[ipopt+fatrop]" time="0.011689">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="best_known[best_known]" time="0.050033">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="consistency[fatrop]" time="0.008160">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="consistency[ipopt]" time="0.010196">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_paper[fatrop]" time="0.008160">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_ipopt[ipopt]" time="0.010196">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="second_order[fatrop]" time="0.008160">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="second_order[ipopt]" time="0.010196">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="reference_agreement[ipopt+fatrop]" time="0.007418">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="best_known[best_known]" time="0.038971">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_safety[fatrop]" time="0.001473">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_safety[ipopt]" time="0.003034">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_timing[fatrop]" time="0.001473">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_timing[ipopt]" time="0.003034">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_agreement[fatrop]" time="0.001473">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_gap[fatrop]" time="0.001473">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_safety[fatrop]" time="0.001595">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_safety[ipopt]" time="0.003167">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_timing[fatrop]" time="0.001595">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_timing[ipopt]" time="0.003167">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_agreement[fatrop]" time="0.001595">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_gap[fatrop]" time="0.001595">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_safety[fatrop]" time="0.001646">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_safety[ipopt]" time="0.003271">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_timing[fatrop]" time="0.001646">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_timing[ipopt]" time="0.003271">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_agreement[fatrop]" time="0.001646">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_gap[fatrop]" time="0.001646">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_safety[fatrop]" time="0.001247">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_safety[ipopt]" time="0.002629">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_timing[fatrop]" time="0.001247">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_timing[ipopt]" time="0.002629">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_agreement[fatrop]" time="0.001247">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_gap[fatrop]" time="0.001247">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_safety[fatrop]" time="0.000969">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_safety[ipopt]" time="0.002147">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_timing[fatrop]" time="0.000969">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_timing[ipopt]" time="0.002147">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_agreement[fatrop]" time="0.000969">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_gap[fatrop]" time="0.000969">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_safety[fatrop]" time="0.001116">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_safety[ipopt]" time="0.002616">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_timing[fatrop]" time="0.001116">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_timing[ipopt]" time="0.002616">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_agreement[fatrop]" time="0.001116">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_gap[fatrop]" time="0.001116">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_safety[fatrop]" time="0.001206">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_safety[ipopt]" time="0.002585">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_timing[fatrop]" time="0.001206">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_timing[ipopt]" time="0.002585">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_agreement[fatrop]" time="0.001206">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_gap[fatrop]" time="0.001206">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_safety[fatrop]" time="0.001127">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_safety[ipopt]" time="0.002342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_timing[fatrop]" time="0.001127">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_timing[ipopt]" time="0.002342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_agreement[fatrop]" time="0.001127">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_gap[fatrop]" time="0.001127">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_safety[fatrop]" time="0.000945">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_safety[ipopt]" time="0.002308">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_timing[fatrop]" time="0.000945">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_timing[ipopt]" time="0.002308">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_agreement[fatrop]" time="0.000945">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_gap[fatrop]" time="0.000945">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_safety[fatrop]" time="0.001145">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_safety[ipopt]" time="0.002407">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_timing[fatrop]" time="0.001145">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_timing[ipopt]" time="0.002407">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_agreement[fatrop]" time="0.001145">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_gap[fatrop]" time="0.001145">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_safety[fatrop]" time="0.001152">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_safety[ipopt]" time="0.002567">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_timing[fatrop]" time="0.001152">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_timing[ipopt]" time="0.002567">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_agreement[fatrop]" time="0.001152">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_gap[fatrop]" time="0.001152">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_safety[fatrop]" time="0.001237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_safety[ipopt]" time="0.002545">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_timing[fatrop]" time="0.001237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_timing[ipopt]" time="0.002545">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_agreement[fatrop]" time="0.001237">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_gap[fatrop]" time="0.001237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_safety[fatrop]" time="0.001151">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_safety[ipopt]" time="0.002477">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_timing[fatrop]" time="0.001151">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_timing[ipopt]" time="0.002477">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_agreement[fatrop]" time="0.001151">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_gap[fatrop]" time="0.001151">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_safety[fatrop]" time="0.001089">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_safety[ipopt]" time="0.002534">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_timing[fatrop]" time="0.001089">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_timing[ipopt]" time="0.002534">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_agreement[fatrop]" time="0.001089">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_gap[fatrop]" time="0.001089">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_safety[fatrop]" time="0.002620">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_safety[ipopt]" time="0.002342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_timing[fatrop]" time="0.002620">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_timing[ipopt]" time="0.002342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_agreement[fatrop]" time="0.002620">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_gap[fatrop]" time="0.002620">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_safety[fatrop]" time="0.001489">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_safety[ipopt]" time="0.003012">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_timing[fatrop]" time="0.001489">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_timing[ipopt]" time="0.003012">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_agreement[fatrop]" time="0.001489">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_gap[fatrop]" time="0.001489">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="consistency[fatrop]" time="0.000914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="consistency[ipopt]" time="0.002047">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_paper[fatrop]" time="0.000914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_ipopt[ipopt]" time="0.002047">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="second_order[fatrop]" time="0.000914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="second_order[ipopt]" time="0.002047">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="reference_agreement[ipopt+fatrop]" time="0.000651">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="best_known[best_known]" time="0.001354">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="consistency[fatrop]" time="0.001093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="consistency[ipopt]" time="0.002529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_paper[fatrop]" time="0.001093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_ipopt[ipopt]" time="0.002529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="second_order[fatrop]" time="0.001093">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="second_order[ipopt]" time="0.002529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="reference_agreement[ipopt+fatrop]" time="0.001009">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="best_known[best_known]" time="0.001734">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="consistency[fatrop]" time="0.002242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="consistency[ipopt]" time="0.007057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_paper[fatrop]" time="0.002242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_ipopt[ipopt]" time="0.007057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="second_order[fatrop]" time="0.002242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="second_order[ipopt]" time="0.007057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="reference_agreement[ipopt+fatrop]" time="0.002122">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="best_known[best_known]" time="0.016601">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="consistency[fatrop]" time="0.001447">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="consistency[ipopt]" time="0.003037">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_paper[fatrop]" time="0.001447">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_ipopt[ipopt]" time="0.003037">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="second_order[fatrop]" time="0.001447">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="second_order[ipopt]" time="0.003037">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="reference_agreement[ipopt+fatrop]" time="0.001019">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="best_known[best_known]" time="0.027585">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="consistency[fatrop]" time="0.001126">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="consistency[ipopt]" time="0.002278">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_paper[fatrop]" time="0.001126">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_ipopt[ipopt]" time="0.002278">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="second_order[fatrop]" time="0.001126">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="second_order[ipopt]" time="0.002278">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="reference_agreement[ipopt+fatrop]" time="0.000846">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="best_known[best_known]" time="0.018714">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="consistency[fatrop]" time="0.001316">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="consistency[ipopt]" time="0.003175">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_paper[fatrop]" time="0.001316">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_ipopt[ipopt]" time="0.003175">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="second_order[fatrop]" time="0.001316">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="second_order[ipopt]" time="0.003175">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="reference_agreement[ipopt+fatrop]" time="0.001061">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="best_known[best_known]" time="0.001501">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="consistency[fatrop]" time="0.001365">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="consistency[ipopt]" time="0.002979">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_paper[fatrop]" time="0.001365">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_ipopt[ipopt]" time="0.002979">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="second_order[fatrop]" time="0.001365">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="second_order[ipopt]" time="0.002979">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="reference_agreement[ipopt+fatrop]" time="0.000918">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="best_known[best_known]" time="0.001456">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="consistency[fatrop]" time="0.001601">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="consistency[ipopt]" time="0.003891">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_paper[fatrop]" time="0.001601">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_ipopt[ipopt]" time="0.003891">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="second_order[fatrop]" time="0.001601">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="second_order[ipopt]" time="0.003891">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="reference_agreement[ipopt+fatrop]" time="0.001216">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="best_known[best_known]" time="0.032853">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="consistency[fatrop]" time="0.002198">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="consistency[ipopt]" time="0.006175">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_paper[fatrop]" time="0.002198">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_ipopt[ipopt]" time="0.006175">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="second_order[fatrop]" time="0.002198">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="second_order[ipopt]" time="0.006175">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="reference_agreement[ipopt+fatrop]" time="0.001893">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="best_known[best_known]" time="0.026354">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="consistency[fatrop]" time="0.001130">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="consistency[ipopt]" time="0.002596">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_paper[fatrop]" time="0.001130">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_ipopt[ipopt]" time="0.002596">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="second_order[fatrop]" time="0.001130">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="second_order[ipopt]" time="0.002596">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="reference_agreement[ipopt+fatrop]" time="0.000807">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="best_known[best_known]" time="0.001577">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="consistency[fatrop]" time="0.001449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="consistency[ipopt]" time="0.003236">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_paper[fatrop]" time="0.001449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_ipopt[ipopt]" time="0.003236">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="second_order[fatrop]" time="0.001449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="second_order[ipopt]" time="0.003236">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="reference_agreement[ipopt+fatrop]" time="0.000949">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="best_known[best_known]" time="0.013773">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="consistency[fatrop]" time="0.001480">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="consistency[ipopt]" time="0.002649">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_paper[fatrop]" time="0.001480">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_ipopt[ipopt]" time="0.002649">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="second_order[fatrop]" time="0.001480">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="second_order[ipopt]" time="0.002649">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="reference_agreement[ipopt+fatrop]" time="0.000882">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="best_known[best_known]" time="0.027059">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="consistency[fatrop]" time="0.001520">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="consistency[ipopt]" time="0.003263">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_paper[fatrop]" time="0.001520">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
      <failure message="pg_inf=1.050e-05 (tolerance 1.0e-05)" type="check_failed">pg_inf=1.050e-05 (tolerance 1.0e-05)</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_ipopt[ipopt]" time="0.003263">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="second_order[fatrop]" time="0.001520">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="second_order[ipopt]" time="0.003263">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
      <failure message="class=1.000e+00 (tolerance 0.0e+00) audited_failed" type="check_failed">class=1.000e+00 (tolerance 0.0e+00) audited_failed</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="reference_agreement[ipopt+fatrop]" time="0.001189">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="best_known[best_known]" time="0.002247">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']" type="check_failed">unverified_repeats=5.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary', 'not stationary', 'not stationary', 'not stationary', 'not stationary']</failure>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="consistency[fatrop]" time="0.001540">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="consistency[ipopt]" time="0.002908">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_paper[fatrop]" time="0.001540">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_ipopt[ipopt]" time="0.002908">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="second_order[fatrop]" time="0.001540">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="second_order[ipopt]" time="0.002908">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="reference_agreement[ipopt+fatrop]" time="0.001224">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="best_known[best_known]" time="0.028013">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="consistency[fatrop]" time="0.001944">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="consistency[ipopt]" time="0.003953">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_paper[fatrop]" time="0.001944">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_ipopt[ipopt]" time="0.003953">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="second_order[fatrop]" time="0.001944">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="second_order[ipopt]" time="0.003953">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="reference_agreement[ipopt+fatrop]" time="0.001528">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="best_known[best_known]" time="0.015383">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="consistency[fatrop]" time="0.001626">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="consistency[ipopt]" time="0.003853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_paper[fatrop]" time="0.001626">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_ipopt[ipopt]" time="0.003853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="second_order[fatrop]" time="0.001626">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="second_order[ipopt]" time="0.003853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="reference_agreement[ipopt+fatrop]" time="0.001314">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="best_known[best_known]" time="0.016494">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="consistency[fatrop]" time="0.001438">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="consistency[ipopt]" time="0.002908">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_paper[fatrop]" time="0.001438">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_ipopt[ipopt]" time="0.002908">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="second_order[fatrop]" time="0.001438">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="second_order[ipopt]" time="0.002908">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="reference_agreement[ipopt+fatrop]" time="0.001298">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="best_known[best_known]" time="0.001742">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="consistency[fatrop]" time="0.001435">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="consistency[ipopt]" time="0.003556">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_paper[fatrop]" time="0.001435">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_ipopt[ipopt]" time="0.003556">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="second_order[fatrop]" time="0.001435">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="second_order[ipopt]" time="0.003556">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="reference_agreement[ipopt+fatrop]" time="0.001293">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="best_known[best_known]" time="0.012331">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="consistency[fatrop]" time="0.001688">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="consistency[ipopt]" time="0.004938">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_paper[fatrop]" time="0.001688">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_ipopt[ipopt]" time="0.004938">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="second_order[fatrop]" time="0.001688">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="second_order[ipopt]" time="0.004938">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="reference_agreement[ipopt+fatrop]" time="0.001983">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="best_known[best_known]" time="0.045123">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="consistency[fatrop]" time="0.002056">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="consistency[ipopt]" time="0.005728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_paper[fatrop]" time="0.002056">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_ipopt[ipopt]" time="0.005728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="second_order[fatrop]" time="0.002056">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="second_order[ipopt]" time="0.005728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="reference_agreement[ipopt+fatrop]" time="0.001955">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="best_known[best_known]" time="0.029274">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="consistency[fatrop]" time="0.001049">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="consistency[ipopt]" time="0.002313">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_paper[fatrop]" time="0.001049">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_ipopt[ipopt]" time="0.002313">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="second_order[fatrop]" time="0.001049">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="second_order[ipopt]" time="0.002313">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="reference_agreement[ipopt+fatrop]" time="0.000766">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="best_known[best_known]" time="0.001628">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="consistency[fatrop]" time="0.001449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="consistency[ipopt]" time="0.010460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_paper[fatrop]" time="0.001449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_ipopt[ipopt]" time="0.010460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="second_order[fatrop]" time="0.001449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="second_order[ipopt]" time="0.010460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="reference_agreement[ipopt+fatrop]" time="0.001150">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="best_known[best_known]" time="0.012298">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="consistency[fatrop]" time="0.001158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="consistency[ipopt]" time="0.002661">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_paper[fatrop]" time="0.001158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_ipopt[ipopt]" time="0.002661">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="second_order[fatrop]" time="0.001158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="second_order[ipopt]" time="0.002661">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="reference_agreement[ipopt+fatrop]" time="0.001105">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="best_known[best_known]" time="0.011490">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="consistency[fatrop]" time="0.001451">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="consistency[ipopt]" time="0.004325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_paper[fatrop]" time="0.001451">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_ipopt[ipopt]" time="0.004325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="second_order[fatrop]" time="0.001451">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="second_order[ipopt]" time="0.004325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="reference_agreement[ipopt+fatrop]" time="0.001268">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="best_known[best_known]" time="0.026791">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
      <failure message="unverified_repeats=1.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary']" type="check_failed">unverified_repeats=1.000e+00 (tolerance 0.0e+00) answers that are not converged stationary points of their copy: ['not stationary']</failure>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="consistency[fatrop]" time="0.002615">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="consistency[ipopt]" time="0.006103">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_paper[fatrop]" time="0.002615">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_ipopt[ipopt]" time="0.006103">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="second_order[fatrop]" time="0.002615">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="second_order[ipopt]" time="0.006103">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="reference_agreement[ipopt+fatrop]" time="0.002312">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="best_known[best_known]" time="0.033340">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="consistency[fatrop]" time="0.001381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="consistency[ipopt]" time="0.002877">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_paper[fatrop]" time="0.001381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_ipopt[ipopt]" time="0.002877">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="second_order[fatrop]" time="0.001381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="second_order[ipopt]" time="0.002877">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="reference_agreement[ipopt+fatrop]" time="0.001072">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="best_known[best_known]" time="0.001949">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="consistency[fatrop]" time="0.001765">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="consistency[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_paper[fatrop]" time="0.001765">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_ipopt[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="second_order[fatrop]" time="0.001765">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="second_order[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="reference_agreement[ipopt+fatrop]" time="0.000950">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="best_known[best_known]" time="0.001632">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="consistency[fatrop]" time="0.001010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="consistency[ipopt]" time="0.001993">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_paper[fatrop]" time="0.001010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_ipopt[ipopt]" time="0.001993">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="second_order[fatrop]" time="0.001010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="second_order[ipopt]" time="0.001993">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="reference_agreement[ipopt+fatrop]" time="0.000719">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="best_known[best_known]" time="0.001480">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="consistency[fatrop]" time="0.001808">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="consistency[ipopt]" time="0.007123">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_paper[fatrop]" time="0.001808">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_ipopt[ipopt]" time="0.007123">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="second_order[fatrop]" time="0.001808">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="second_order[ipopt]" time="0.007123">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="reference_agreement[ipopt+fatrop]" time="0.001360">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="best_known[best_known]" time="0.028250">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="consistency[fatrop]" time="0.001223">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="consistency[ipopt]" time="0.003002">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_paper[fatrop]" time="0.001223">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_ipopt[ipopt]" time="0.003002">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="second_order[fatrop]" time="0.001223">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="second_order[ipopt]" time="0.003002">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="reference_agreement[ipopt+fatrop]" time="0.000966">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="best_known[best_known]" time="0.064779">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="consistency[fatrop]" time="0.001252">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="consistency[ipopt]" time="0.002779">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_paper[fatrop]" time="0.001252">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_ipopt[ipopt]" time="0.002779">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="second_order[fatrop]" time="0.001252">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="second_order[ipopt]" time="0.002779">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="reference_agreement[ipopt+fatrop]" time="0.001034">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="best_known[best_known]" time="0.002580">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="consistency[fatrop]" time="0.001637">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="consistency[ipopt]" time="0.003005">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_paper[fatrop]" time="0.001637">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_ipopt[ipopt]" time="0.003005">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="second_order[fatrop]" time="0.001637">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="second_order[ipopt]" time="0.003005">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="reference_agreement[ipopt+fatrop]" time="0.001434">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="best_known[best_known]" time="0.015018">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="consistency[fatrop]" time="0.001817">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="consistency[ipopt]" time="0.003529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_paper[fatrop]" time="0.001817">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_ipopt[ipopt]" time="0.003529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="second_order[fatrop]" time="0.001817">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="second_order[ipopt]" time="0.003529">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="reference_agreement[ipopt+fatrop]" time="0.001745">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="best_known[best_known]" time="0.002463">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="consistency[fatrop]" time="0.001874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="consistency[ipopt]" time="0.003634">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_paper[fatrop]" time="0.001874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_ipopt[ipopt]" time="0.003634">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="second_order[fatrop]" time="0.001874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="second_order[ipopt]" time="0.003634">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="reference_agreement[ipopt+fatrop]" time="0.001478">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="best_known[best_known]" time="0.021037">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="consistency[fatrop]" time="0.001678">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="consistency[ipopt]" time="0.004609">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_paper[fatrop]" time="0.001678">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_ipopt[ipopt]" time="0.004609">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="second_order[fatrop]" time="0.001678">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="second_order[ipopt]" time="0.004609">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="reference_agreement[ipopt+fatrop]" time="0.001327">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="best_known[best_known]" time="0.027818">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="consistency[fatrop]" time="0.001268">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="consistency[ipopt]" time="0.002672">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_paper[fatrop]" time="0.001268">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_ipopt[ipopt]" time="0.002672">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="second_order[fatrop]" time="0.001268">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="second_order[ipopt]" time="0.002672">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="reference_agreement[ipopt+fatrop]" time="0.000888">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="best_known[best_known]" time="0.001586">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="optimality_gap[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="timing[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_safety[fatrop]" time="0.000978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_safety[ipopt]" time="0.002543">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_timing[fatrop]" time="0.000978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_timing[ipopt]" time="0.002543">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_agreement[fatrop]" time="0.000978">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_gap[fatrop]" time="0.000978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_safety[fatrop]" time="0.000938">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_safety[ipopt]" time="0.002317">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_timing[fatrop]" time="0.000938">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_timing[ipopt]" time="0.002317">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_agreement[fatrop]" time="0.000938">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_gap[fatrop]" time="0.000938">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="(suite).(suite)" name="gap_policy[fatrop]" time="0.000000">
      <properties>
        <property name="role" value="suite" />
        <property name="tolerances" value="share share_margin" />
      </properties>
    </testcase>
  </testsuite>
</testsuites>